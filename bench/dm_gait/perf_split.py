#!/usr/bin/env python3
"""Where a CMC run's CPU time goes, from a perf profile with call graphs (issue 17, Measure).

    perf record -F 100 --call-graph dwarf,16384 -o perf.data build/bin/kneesim run SETUP_CMC.xml
    perf script --no-inline -F ip,sym,dso -i perf.data > stacks.txt
    python3 bench/dm_gait/perf_split.py stacks.txt

Prints two tables of the samples' shares (each sample counted once):
  by part: the sample's own code (its innermost frame), attributed to the first frame from the leaf up that names
    a part: contact (the contact plugin, the geometry and contact-backend libraries: BVH, rays), ligaments (their
    plugin), muscles (their plugin and curves), paths (libkneesim_paths: wraps, ellipsoid geodesics), which are
    charged to the ligament or the muscle above them, Simbody (multibody kinematics, constraints, mass matrix:
    SimTKsimbody), IPOPT (SimTKIpopt in SimTKmath), CVODE (SUNDIALS, the integrator layer), SimTKcommon/math other,
    kneesim's framework, model and tools. libc, libm, libstdc++, LAPACK/BLAS and unknown frames are charged to the
    first named part above them (their caller's cost).
  by phase: the outermost frame of the CMC's phases: the window's computeControls (split into potentials, the
    optimisation, excitations and the rest), the windows' integration (StepIntegrator::stepTo called by CMCTool),
    the initial settles, the pre-roll's followDesiredKinematics, the model's loading, and the rest.
Standard library only."""
import collections
import re
import sys

PARTS = [
    ("contact", lambda s, d: re.search(r"kneesim_contact|kneesim_geometry", d)),
    ("ligaments", lambda s, d: "kneesim_ligaments" in d or "Ligament" in s),
    ("muscles", lambda s, d: "kneesim_muscle" in d or "Muscle" in s),
    ("paths", lambda s, d: "kneesim_paths" in d),
    ("CVODE (SUNDIALS, integrator layer)", lambda s, d: "sundials" in d or "kneesim_simulation" in d),
    ("IPOPT", lambda s, d: "Ipopt" in s or "ipopt" in d),
    ("Simbody (multibody)", lambda s, d: "SimTKsimbody" in d),
    ("SimTKcommon/math (other)", lambda s, d: "SimTKcommon" in d or "SimTKmath" in d),
    ("kneesim framework/model", lambda s, d: re.search(r"kneesim_(framework|model|functions|io)", d)),
    ("kneesim tools (CMC, controller)", lambda s, d: "kneesim_tools" in d or d.endswith("bin/kneesim")),
    ("kernel", lambda s, d: "kernel" in d),
]


def part_of(frames):
    for k, (sym, dso) in enumerate(frames):
        for name, test in PARTS:
            if test(sym, dso):
                if name == "paths":  # whose path: the ligament or muscle above it
                    for sym2, dso2 in frames[k + 1:]:
                        if "kneesim_ligaments" in dso2 or "Ligament" in sym2:
                            return "ligaments (their paths)"
                        if "kneesim_muscle" in dso2 or "Muscle" in sym2:
                            return "muscles (their paths)"
                    return "paths (other)"
                return name
    return "other (libc, libm, unknown)"


def phase_of(frames):
    root_first = [sym for sym, _ in reversed(frames)]
    for k, sym in enumerate(root_first):
        if "KneeCMCController::computeControls" in sym:
            for sym2 in root_first[k + 1:]:
                if "KneeCMCController::potentials" in sym2:
                    return "window: potentials"
                if "KneeCMCController::optimise" in sym2:
                    return "window: optimisation (IPOPT)"
                if "KneeCMCController::excitations" in sym2:
                    return "window: excitations"
            return "window: computeControls, other"
        if re.search(r"StepIntegrator::stepTo", sym):
            return "integration (CMCTool's integrator)"
        if "settleInitialFreeCoordinates" in sym or "QuasiStaticSettler::settle" in sym:
            return "initial settles"
        if "followDesiredKinematics" in sym:
            return "pre-roll (followDesiredKinematics)"
        if "loadAndBuildModel" in sym or "kneesim::loadModel" in sym:
            return "loading the model"
    return "other"


def samples(path):
    frames = []
    with open(path, errors="replace") as f:
        for line in f:
            line = line.strip()
            if not line:
                if frames:
                    yield frames
                frames = []
                continue
            m = re.match(r"^[0-9a-f]+\s+(.*?)\s+\(([^)]*)\)$", line)
            if m:
                frames.append((m.group(1), m.group(2)))
    if frames:
        yield frames


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: perf_split.py STACKS.txt (perf script --no-inline -F ip,sym,dso)")
    by_part, by_phase, cross = collections.Counter(), collections.Counter(), collections.Counter()
    n = 0
    for frames in samples(sys.argv[1]):
        n += 1
        p, ph = part_of(frames), phase_of(frames)
        by_part[p] += 1
        by_phase[ph] += 1
        cross[(ph, p)] += 1
    print(f"{n} samples")
    print("\n| part (self time, callees in libc/libm/LAPACK charged to their caller) | share |\n|---|---|")
    for p, c in by_part.most_common():
        print(f"| {p} | {100 * c / n:.1f} % |")
    print("\n| phase | share | its largest parts |\n|---|---|---|")
    for ph, c in by_phase.most_common():
        parts = sorted(((cc, p) for (phh, p), cc in cross.items() if phh == ph), reverse=True)[:4]
        print(f"| {ph} | {100 * c / n:.1f} % | " + ", ".join(f"{p} {100 * cc / n:.1f}" for cc, p in parts) + " |")


if __name__ == "__main__":
    main()
