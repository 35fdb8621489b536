#!/usr/bin/env python3
"""Join two BVH clips into one BVH of two subjects (two ROOTs), for tests and
reports on several subjects.

usage: join_subjects.py A.bvh B.bvh OUT.bvh [--shift-x DX] [--prefix B_]

The second clip's joints get the prefix; its root's first channel (its
Xposition in the clips of the data folder) is moved by DX file units, so the
two bodies stand apart. Both clips must have the same frame time; the output
has the shorter clip's frame count.
"""
import argparse
import re


def parse(path):
    with open(path, newline="", encoding="utf-8") as f:
        text = f.read().replace("\r\n", "\n").replace("\r", "\n")
    hierarchy, found, motion = text.partition("MOTION")
    if not found:
        raise SystemExit(f"{path}: no MOTION section")
    lines = [line for line in motion.strip().split("\n") if line.strip()]
    frame_time = float(lines[1].split(":", 1)[1])
    return hierarchy.replace("HIERARCHY", "", 1).strip(), frame_time, lines[2:]


def main():
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("a")
    parser.add_argument("b")
    parser.add_argument("out")
    parser.add_argument("--shift-x", type=float, default=150.0,
                        help="added to the second root's first channel (file units; default 150)")
    parser.add_argument("--prefix", default="B_",
                        help="prefix of the second subject's joint names (default B_)")
    args = parser.parse_args()
    first, time_a, frames_a = parse(args.a)
    second, time_b, frames_b = parse(args.b)
    if abs(time_a - time_b) > 1e-9:
        raise SystemExit(f"frame times differ: {time_a} and {time_b}")
    second = re.sub(r"(ROOT|JOINT)(\s+)(\S.*)",
                    lambda m: m.group(1) + m.group(2) + args.prefix + m.group(3), second)
    count = min(len(frames_a), len(frames_b))
    out = ["HIERARCHY", first, second, "MOTION", f"Frames: {count}", f"Frame Time: {time_a:.7g}"]
    for a, b in zip(frames_a[:count], frames_b[:count]):
        values = b.split()
        values[0] = f"{float(values[0]) + args.shift_x:.6f}"
        out.append(a.strip() + " " + " ".join(values))
    with open(args.out, "w", encoding="utf-8") as f:
        f.write("\n".join(out) + "\n")
    print(f"wrote {args.out}: 2 subjects, {count} frames")


if __name__ == "__main__":
    main()
