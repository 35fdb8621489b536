#!/usr/bin/env python3
"""Join BVH clips of one skeleton into one long motion, for benchmarks.

usage: concat_bvh.py OUT.bvh CLIP.bvh [CLIP.bvh ...] [--repeat N]

Long real captures are rare; the benchmarks' 10-minute motions are real
clips played one after another (the list N times). The first clip gives the
hierarchy and the frame time; every clip must have as many values per frame.
The root's horizontal position channels continue from where the previous
clip ended, so the travelled path has no jumps; the vertical one (the root
position channel that varies least over the first clip) is left as it is.
"""
import sys


def parse(path):
    with open(path, encoding="utf-8") as f:
        text = f.read()
    hierarchy, found, motion = text.partition("MOTION")
    if not found:
        sys.exit(f"{path}: no MOTION section")
    lines = [line for line in motion.splitlines() if line.strip()]
    frame_count = int(lines[0].split(":", 1)[1])
    frame_time = lines[1].split(":", 1)[1].strip()
    frames = [[float(v) for v in line.split()] for line in lines[2:2 + frame_count]]
    # The root's channels: the first CHANNELS line of the hierarchy.
    for line in hierarchy.splitlines():
        words = line.split()
        if words and words[0] == "CHANNELS":
            channels = words[2:2 + int(words[1])]
            break
    else:
        channels = []
    return hierarchy, frame_time, frames, channels


def main(args):
    repeat = 1
    if "--repeat" in args:
        at = args.index("--repeat")
        repeat = int(args[at + 1])
        del args[at:at + 2]
    if len(args) < 2:
        sys.exit(__doc__)
    out, clips = args[0], args[1:] * repeat
    hierarchy, frame_time, _, channels = parse(clips[0])
    motions = [parse(path)[2] for path in clips]
    width = len(motions[0][0])
    for path, frames in zip(clips, motions):
        if any(len(frame) != width for frame in frames):
            sys.exit(f"{path}: not as many values per frame as {clips[0]}")
    positions = [i for i, name in enumerate(channels) if name.lower().endswith("position")]
    vertical = None
    if len(positions) == 3:
        first = motions[0]
        ranges = [max(f[i] for f in first) - min(f[i] for f in first) for i in positions]
        vertical = positions[ranges.index(min(ranges))]
    horizontal = [i for i in positions if i != vertical]
    joined = []
    for frames in motions:
        shift = {i: (joined[-1][i] - frames[0][i]) if joined else 0.0 for i in horizontal}
        for frame in frames:
            frame = list(frame)
            for i in horizontal:
                frame[i] += shift[i]
            joined.append(frame)
    with open(out, "w", encoding="utf-8") as f:
        f.write(hierarchy.rstrip() + "\nMOTION\n")
        f.write(f"Frames: {len(joined)}\nFrame Time: {frame_time}\n")
        for frame in joined:
            f.write(" ".join(f"{v:.6g}" for v in frame) + "\n")
    print(f"{out}: {len(joined)} frames from {len(clips)} clips")


if __name__ == "__main__":
    main(sys.argv[1:])
