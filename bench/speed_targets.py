#!/usr/bin/env python3
"""The speed targets of bench/README.md in one run: reading, the snapshot tree,
publishing. Prints every ratio and time against its target; reports only, and
exits 0 whatever the numbers (a speed target is for an idle machine; the
load average is printed before and after).

usage: bench/speed_targets.py [--quick] [--runs N] [BUILD_DIR]   (default: build, 5 runs)

  reading   `dyncomic info` against `assimp info` on cmu-131 x 10 (33,430
            frames), alone and with a CPU-bound process beside it; MB/s of
            `info` against ~1 GB/s per core of parsing.
  tree      `dyncomic tree` on the 10-minute 120 fps motion (cmu-131 x 22,
            73,546 frames) with the default -j (one per core) and -j 1, and on
            its first eighth: 8x the frames against 9x the time; peak memory.
  publish   `dyncomic comic ... --layout a4-storyboard`, tree included: the
            default comic and every leaf (--panels 990, 36 pages); every
            leaf as one PNG at 300 dpi, once: its peak memory.
Times are medians of N runs (wall, and user+system CPU). --quick: one run of
each, for CI (about a minute on 2 cores). The motions are made under
$TMPDIR (default /tmp) from ../shared/data with bench/concat_bvh.py.
"""
import os, re, shutil, statistics, subprocess, sys, tempfile, time

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(here)
args = sys.argv[1:]
quick = "--quick" in args
args = [a for a in args if a != "--quick"]
runs = 5
if "--runs" in args:
    i = args.index("--runs")
    runs = int(args[i + 1])
    del args[i:i + 2]
if quick:
    runs = 1
build = os.path.abspath(args[0]) if args else os.path.join(root, "build")
dyncomic = os.path.join(build, "dyncomic")
shared = os.path.join(os.path.dirname(root), "shared", "data")
work = os.path.join(os.environ.get("TMPDIR", "/tmp"), "dyncomic_speed")
os.makedirs(work, exist_ok=True)


def load():
    return "load average %s" % " ".join(open("/proc/loadavg").read().split()[:3])


def motion(name, repeat, eighth=False):
    path = os.path.join(work, name)
    if os.path.exists(path):
        return path
    clips = sorted(os.path.join(shared, "cmu-131", f) for f in os.listdir(os.path.join(shared, "cmu-131"))
                   if f.endswith(".bvh"))
    full = path + ".full" if eighth else path
    subprocess.run([sys.executable, os.path.join(root, "bench", "concat_bvh.py"), full, *clips,
                    "--repeat", str(repeat)], check=True, stdout=subprocess.DEVNULL)
    if eighth:  # the first eighth of the frames
        head, _, body = open(full).read().partition("MOTION")
        lines = body.strip("\n").split("\n")
        keep = int(re.search(r"Frames:\s*(\d+)", lines[0]).group(1)) // 8
        with open(path, "w") as out:
            out.write(head + "MOTION\nFrames: %d\n%s\n%s\n" % (keep, lines[1], "\n".join(lines[2:2 + keep])))
        os.remove(full)
    return path


def measure(command, n=None, warm=True):
    """Median wall and CPU seconds and the largest peak memory (MB) of n runs,
    after one that warms the caches unless `warm` is false.
    The command is started and waited for directly (its resource usage from
    wait4), so that no helper's start-up adds to a run of tens of
    milliseconds."""
    n = runs if n is None else n
    walls, cpus, peaks = [], [], []
    for _ in range(n + warm):  # with `warm`, the first is not counted
        start = time.monotonic()
        child = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        _, status, usage = os.wait4(child.pid, 0)
        walls.append(time.monotonic() - start)
        child.returncode = os.waitstatus_to_exitcode(status)
        if child.returncode != 0:
            raise subprocess.CalledProcessError(child.returncode, command)
        cpus.append(usage.ru_utime + usage.ru_stime)
        peaks.append(usage.ru_maxrss / 1024)  # KiB on Linux
    if warm:
        del walls[0], cpus[0]
    return statistics.median(walls), statistics.median(cpus), max(peaks)


def verdict(text, good):
    print("  %-4s %s" % ("ok" if good else "MISS", text))


print("dyncomic speed targets (%s, %d run%s each; %s; %d cores)" %
      ("quick" if quick else "full", runs, "" if runs == 1 else "s", load(), os.cpu_count()))
if not os.path.isdir(shared):
    print("skipped: ../shared/data is absent")
    sys.exit(0)

# Reading.
def reading():
    x10 = motion("cmu131_x10.bvh", 10)
    megabytes = os.path.getsize(x10) / 1e6
    info = measure([dyncomic, "info", x10])
    print("reading: cmu-131 x 10 (%.1f MB)" % megabytes)
    print("  dyncomic info: %.3f s wall (%.0f MB/s), %.3f s CPU (%.0f MB per CPU second; the parse limit is"
          " ~1,000 MB/s per core), %.0f MB peak"
          % (info[0], megabytes / info[0], info[1], megabytes / max(info[1], 1e-9), info[2]))
    if shutil.which("assimp"):
        assimp = measure(["assimp", "info", x10])
        print("  assimp info:   %.3f s wall" % assimp[0])
        verdict("idle: %.1fx assimp (target >= 10x)" % (assimp[0] / info[0]), assimp[0] / info[0] >= 10)
        # A CPU-bound process on one core beside both.
        burner = subprocess.Popen([sys.executable, "-c", "while True: pass"])
        try:
            info_busy = measure([dyncomic, "info", x10])
            assimp_busy = measure(["assimp", "info", x10])
        finally:
            burner.kill()
            burner.wait()
        verdict("beside a CPU-bound process: dyncomic %.3f s, assimp %.3f s: %.1fx (target >= 6x)"
                % (info_busy[0], assimp_busy[0], assimp_busy[0] / info_busy[0]),
                assimp_busy[0] / info_busy[0] >= 6)
    else:
        print("  assimp is not installed (apt-get install assimp-utils): no ratio")


# The tree.
def tree():
    ten = motion("cmu131_10min.bvh", 22)
    eighth = motion("cmu131_10min_eighth.bvh", 22, eighth=True)
    tree = measure([dyncomic, "tree", ten])
    tree_1 = measure([dyncomic, "tree", ten, "-j", "1"])
    small = measure([dyncomic, "tree", eighth])
    small_1 = measure([dyncomic, "tree", eighth, "-j", "1"])
    print("snapshot tree: 10 minutes (73,546 frames) and its first eighth")
    verdict("10 minutes, default -j: %.2f s wall (target <= 2.0 s), %.2f s CPU, %.0f MB peak (target <= 300 MB)"
            % (tree[0], tree[1], tree[2]), tree[0] <= 2.0 and tree[2] <= 300)
    verdict("10 minutes, -j 1: %.2f s wall (target <= 3.5 s), %.2f s CPU" % (tree_1[0], tree_1[1]),
            tree_1[0] <= 3.5)
    verdict("8x the frames: %.2fx the wall time, %.2fx the CPU time at -j 1 (target <= 9x); eighth %.2f s wall"
            % (tree[0] / small[0], tree_1[1] / small_1[1], small[0]), tree_1[1] / small_1[1] <= 9)


# Publishing.
def publishing():
    ten = motion("cmu131_10min.bvh", 22)
    pdf = os.path.join(work, "comic.pdf")
    comic = measure([dyncomic, "comic", ten, "-o", pdf, "--layout", "a4-storyboard"])
    every = measure([dyncomic, "comic", ten, "-o", pdf, "--layout", "a4-storyboard", "--panels", "990"])
    png = os.path.join(work, "comic.png")
    # Once (half a minute): a page's raster at a time, so memory stays that of the PDF.
    raster = measure([dyncomic, "comic", ten, "-o", png, "--layout", "a4-storyboard", "--panels", "990",
                      "--dpi", "300"], n=1, warm=False)
    print("publishing: the 10-minute motion, tree included, a4-storyboard PDF")
    verdict("default comic: %.2f s wall (target <= 3.0 s), %.2f s CPU, %.0f MB peak" % comic, comic[0] <= 3.0)
    verdict("every leaf (--panels 990): %.2f s wall (target <= 4.0 s), %.2f s CPU, %.0f MB peak" % every,
            every[0] <= 4.0)
    verdict("every leaf as one PNG at 300 dpi: %.1f s wall, %.0f MB peak (target: one page's raster, "
            "about 35 MB, above the PDF's %.0f MB)" % (raster[0], raster[2], every[2]),
            raster[2] <= every[2] + 2 * 35)


# A failing command (a missing build, a motion that cannot be made) ends its
# section, not the report.
for section in (reading, tree, publishing):
    try:
        section()
    except (subprocess.CalledProcessError, OSError) as error:
        print("  FAILED: %s" % error)
print(load())
