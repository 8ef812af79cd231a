"""Mitsuba 3's path tracer on the project's path-traced Cornell box, timed.

The box is Mitsuba's own `cornell_box()`, the scene chapter 08's box was copied from, with its
light's surface made black (the project's lights reflect nothing) and paths as the project's
`cornell-box-path.toml` traces them: `max_depth = 8` (segments, the camera ray's and the last
light sample's included: the project's 6) and `rr_depth = 5` (the project's `roulette_depth = 4`).
Its film is 256 × 256 with Mitsuba's default Gaussian filter, as the project's box has.

Usage: mitsuba_box.py SAMPLER SPP SEED OUT.exr. It renders once to compile its kernels, then
again, timed, and prints the seconds of the second render; the image goes to OUT.exr.
"""

import os
import sys
import time

# Mitsuba's vectorised CPU variant compiles with LLVM; Debian's LLVM 14 and 15 cannot select one
# of its instructions, LLVM 19 can.
LLVM = "/usr/lib/x86_64-linux-gnu/libLLVM-19.so"
if os.path.exists(LLVM):
    os.environ.setdefault("DRJIT_LIBLLVM_PATH", LLVM)

import mitsuba as mi  # noqa: E402

mi.set_variant("llvm_ad_rgb")


def scene(sampler, spp, seed):
    box = mi.cornell_box()
    box["integrator"] = {"type": "path", "max_depth": 8, "rr_depth": 5}
    box["sensor"]["sampler"] = {"type": sampler, "sample_count": spp, "seed": seed}
    box["sensor"]["film"]["width"] = 256
    box["sensor"]["film"]["height"] = 256
    box["black"] = {"type": "diffuse", "reflectance": {"type": "rgb", "value": [0.0, 0.0, 0.0]}}
    box["light"]["bsdf"] = {"type": "ref", "id": "black"}
    return mi.load_dict(box)


def main():
    sampler, spp, seed, out = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
    box = scene(sampler, spp, seed)
    mi.render(box, spp=spp, seed=seed + 1)
    start = time.perf_counter()
    image = mi.render(box, spp=spp, seed=seed)
    mi.Bitmap(image).write(out)
    print(time.perf_counter() - start)


if __name__ == "__main__":
    main()
