#!/usr/bin/env python3
"""Does the number of sample patterns change the error? RMS error against a converged image.

Every pixel draws its samples from one of the frame's scrambled patterns
(core/render/sample_pattern.h); at many samples per pixel the frame makes
fewer of them, so that the table stays small enough for the caches. This
renders a crop of scenes/bench/spheres4000.rib still, defocused and moving,
at PixelSamples 8 8 with several pattern counts (Option "sampling"
"patterns") and sampling seeds, and prints each count's RMS error (idiff)
against a 32x32-sample render of 2048 patterns, mean and spread over the
seeds; out/bench/sample_table_quality.md keeps the table.

    python3 tests/bench/sample_table_quality.py [--seeds 4] [--build build]
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import motion_blur_benchmark  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
COUNTS = [2048, 1024, 512, 256, 128]
VARIANTS = {
    "still": "",
    "defocus": "DepthOfField 8 1 30\n",
    "moving": None,  # motion_blur_benchmark.moving(): every sphere 20 pixels
}


def variant_scene(base, name, samples, patterns, seed, out):
    text = motion_blur_benchmark.moving(base) if name == "moving" else VARIANTS[name] + base
    text = re.sub(r"^PixelSamples .*$", f"PixelSamples {samples} {samples}", text, flags=re.M)
    text = re.sub(r"^Display .*$", f'Display "{out}" "openexr" "rgba"', text, flags=re.M)
    head = f'CropWindow 0.4 0.6 0.4 0.6\nOption "sampling" "seed" [{seed}] "patterns" [{patterns}]\n'
    return head + text


def render(reyes, rib_text, work, tag):
    rib = os.path.join(work, tag + ".rib")
    with open(rib, "w") as f:
        f.write(rib_text)
    subprocess.run([reyes, rib, "--quiet"], check=True)


def rms(a, b):
    r = subprocess.run(["idiff", "-a", a, b], capture_output=True, text=True)
    m = re.search(r"RMS error = (\S+)", r.stdout)
    if not m:
        raise RuntimeError(f"idiff gave no RMS error for {a} and {b}:\n{r.stdout}{r.stderr}")
    return float(m.group(1))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seeds", type=int, default=4, help="sampling seeds per pattern count")
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--out", default=os.path.join(ROOT, "out", "bench"))
    args = parser.parse_args()
    reyes = os.path.join(args.build, "bin", "reyes")
    with open(os.path.join(ROOT, "scenes", "bench", "spheres4000.rib")) as f:
        base = f.read()
    rows = []
    with tempfile.TemporaryDirectory() as work:
        for name in VARIANTS:
            reference = os.path.join(work, f"{name}_ref.exr")
            print(f"sample_table_quality: {name}: reference (32x32 samples, 2048 patterns)", flush=True)
            render(reyes, variant_scene(base, name, 32, 2048, 0, reference), work, f"{name}_ref")
            for count in COUNTS:
                errors = []
                for seed in range(1, args.seeds + 1):
                    image = os.path.join(work, f"{name}_{count}_{seed}.exr")
                    render(reyes, variant_scene(base, name, 8, count, seed, image), work, f"{name}_{count}_{seed}")
                    errors.append(rms(image, reference))
                    os.remove(image)
                mean = statistics.mean(errors)
                spread = statistics.stdev(errors) if len(errors) > 1 else 0.0
                rows.append((name, count, mean, spread))
                print(f"{name:8s} {count:5d} patterns: RMS error {mean:.3e} (sd {spread:.1e} over {len(errors)} seeds)",
                      flush=True)
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, "sample_table_quality.md")
    with open(path, "w") as f:
        f.write("# RMS error against a converged image, by number of sample patterns\n\n"
                "A crop of scenes/bench/spheres4000.rib at PixelSamples 8 8 (the frame makes 256 patterns there),"
                f" {args.seeds} sampling seeds each; the reference has 32x32 samples and 2048 patterns.\n\n"
                "| scene | patterns | RMS error (mean) | sd over seeds |\n|---|---|---|---|\n")
        for name, count, mean, spread in rows:
            f.write(f"| {name} | {count} | {mean:.3e} | {spread:.1e} |\n")
    print(f"sample_table_quality: report {os.path.relpath(path, ROOT)}")


if __name__ == "__main__":
    main()
