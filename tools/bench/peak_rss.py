#!/usr/bin/python3
"""Peak resident memory of a command (GNU time is not installed here).

    /usr/bin/python3 tools/bench/peak_rss.py CMD [ARGS...]

Runs CMD, waits, and prints to stderr "peak_rss_mb=N wall_s=S status=R", N
from getrusage(RUSAGE_CHILDREN).ru_maxrss: the kernel's high-water mark
(VmHWM) of the largest child, exact rather than sampled. Exits with CMD's status.
"""
import resource
import subprocess
import sys
import time

if len(sys.argv) < 2:
    sys.exit(__doc__)
start = time.monotonic()
status = subprocess.call(sys.argv[1:])
wall = time.monotonic() - start
peak_kb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
print(f"peak_rss_mb={peak_kb / 1024:.1f} wall_s={wall:.1f} status={status}", file=sys.stderr)
sys.exit(status)
