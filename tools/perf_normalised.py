#!/usr/bin/env python3
"""Per-function time of `perf record` profiles, in units of a reference set of functions.

A shared virtual machine's speed can drift by two times within minutes, more than most changes
at scale are worth, so two builds' CPU times are then hard to compare. The reference functions
compute on data already in the core's cache (the controller's activations, the random draws,
the vector maths), so their time follows the machine's speed of the moment; each function's
time divided by theirs is what a change to the memory traffic moves. (The controller's layer
sums are not among them: they read the robots' weights, which at 100,000 robots come from
memory.) This compares builds at one size; a size against another is compared in raw CPU time,
alternated (`bench_scale --rounds`), since even these functions run a little slower in a large
swarm. docs/performance.md says where this was used. Needs `perf` (Debian's linux-perf package).

  perf record -e cpu-clock -o a1.data build-a/bench/bench_scale --sizes 100000 --generations 1 --min-cpu 0
  perf record -e cpu-clock -o b1.data build-b/bench/bench_scale --sizes 100000 --generations 1 --min-cpu 0
  (alternated, a few of each)
  tools/perf_normalised.py a1.data,a2.data b1.data,b2.data

Prints the total of each group (the mean over its profiles), then the functions with the most
time, each group's figure and the difference.
"""
import re
import signal
import subprocess
import sys

REFERENCE = ['TanhArray', 'NextBits', 'RandomStream::Normal', 'SinCos', 'Atan2',
             'WrapAngle']
# '  12.34%  [.] name', then perf's IPC columns after two or more spaces (a name has single
# spaces at most: '(anonymous namespace)').
LINE = re.compile(r'\s+([0-9.]+)%\s+\[.\]\s+(.+)$')


def shares(path):
    """Each function's share of the profile's samples, in percent."""
    report = subprocess.run(['perf', 'report', '-i', path, '--no-children', '--sort', 'symbol'],
                            capture_output=True, text=True, check=True).stdout
    result = {}
    for line in report.splitlines():
        match = LINE.match(line)
        if match:
            name = re.split(r'\s{2,}', match.group(2).strip())[0]
            result[name] = result.get(name, 0.0) + float(match.group(1))
    return result


def normalised(path):
    profile = shares(path)
    reference = sum(v for k, v in profile.items() if any(r in k for r in REFERENCE))
    if reference == 0:
        sys.exit(f'{path}: none of the reference functions has a sample')
    return {k: v / reference for k, v in profile.items()}


def group_mean(paths):
    profiles = [normalised(p) for p in paths]
    names = set().union(*profiles)
    return {k: sum(p.get(k, 0.0) for p in profiles) / len(profiles) for k in names}


def main():
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # quietly, when piped into head
    if len(sys.argv) != 3:
        sys.exit('usage: perf_normalised.py A1.data[,A2.data...] B1.data[,B2.data...]')
    a, b = (group_mean(arg.split(',')) for arg in sys.argv[1:3])
    print(f'total {sum(a.values()):.3f} {sum(b.values()):.3f}')
    names = sorted(set(a) | set(b), key=lambda k: -max(a.get(k, 0.0), b.get(k, 0.0)))
    for k in names[:20]:
        print(f'{a.get(k, 0.0):6.3f} {b.get(k, 0.0):6.3f} {b.get(k, 0.0) - a.get(k, 0.0):+6.3f} '
              f'{k[:70]}')


if __name__ == '__main__':
    main()
