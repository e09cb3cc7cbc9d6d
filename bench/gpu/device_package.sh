# Sourced by the device runs (run_forward_on_device.sh, run_dm_gait_on_device.sh) from the repository root: unpacks
# .devpkg/kneesim-pkg.tar.xz (bench/gpu/package_for_device.sh) into $pkg and puts its libraries on LD_LIBRARY_PATH
# (the plugins link against one another: ligaments on opensim_basics).
pkg=/tmp/kneesim-pkg
rm -rf "$pkg" && mkdir -p "$pkg" && tar -C "$pkg" -xJf .devpkg/kneesim-pkg.tar.xz || exit 1
export LD_LIBRARY_PATH=$pkg/lib:$pkg/plugins
