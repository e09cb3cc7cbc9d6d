#!/usr/bin/env bash
# Packs what the end-to-end GPU runs need on the device machine (which has no Simbody, no tinyxml2 and no
# LAPACK) into the git-ignored .devpkg/kneesim-pkg.tar.xz: kneesim, kneesim_make_knee, the plugins, our
# shared libraries and the non-glibc libraries they load here. Run from the repository root after a full
# build with CUDA (build/, nvcc found at configure time). The device run unpacks it and sets LD_LIBRARY_PATH.
set -euo pipefail
build=${1:-build}
[ -f "$build/lib/libkneesim_geometry_cuda.so" ] || { echo "$build was configured without CUDA: no libkneesim_geometry_cuda.so" >&2; exit 1; }
stage=$(mktemp -d)
mkdir -p "$stage/bin" "$stage/plugins" "$stage/lib" .devpkg
cp "$build/bin/kneesim" "$build/bin/kneesim_make_knee" "$stage/bin/"
for t in geometry_gpu_tests contact_tests gpu_contact_bench; do [ -x "$build/bin/$t" ] && cp "$build/bin/$t" "$stage/bin/"; done
cp "$build"/plugins/*.so "$stage/plugins/"
cp "$build"/lib/*.so "$stage/lib/"
# The test binaries load plugins from the folder compiled into them: the device run links it to plugins/.
(cd "$build/plugins" && pwd) >"$stage/build_plugin_dir"
# Every library the binaries and plugins resolve outside our build, except glibc's own (the device has it).
for f in "$stage"/bin/* "$stage"/plugins/*.so "$stage"/lib/*.so; do
  ldd "$f" | awk '/=> \// {print $3}'
done | sort -u | grep -v "/$build/" | grep -Ev '/(libc|libm|libdl|librt|libpthread|ld-linux[^/]*)\.so' |
  while read -r lib; do cp -L "$lib" "$stage/lib/"; done
tar -C "$stage" -cJf .devpkg/kneesim-pkg.tar.xz.new . && mv .devpkg/kneesim-pkg.tar.xz.new .devpkg/kneesim-pkg.tar.xz
rm -rf "$stage"
grep -qx '/.devpkg/' .git/info/exclude || echo '/.devpkg/' >> .git/info/exclude
ls -la .devpkg/kneesim-pkg.tar.xz
