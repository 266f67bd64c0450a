#!/bin/sh
# The install step of the peer benchmark (benchmarks/bench_heun_peer.py): Octave from Debian's
# packages. Motygin's Heun_functions (GPL v3) is not shipped with heundisk and not downloaded
# here: clone it yourself and point HEUN_PEER_DIR at the checkout (a bare clone works too):
#   git clone https://github.com/motygin/Heun_functions /opt/Heun_functions
#   HEUN_PEER_DIR=/opt/Heun_functions make bench-peer
set -e
if command -v octave-cli >/dev/null 2>&1; then
    echo "octave: $(octave-cli --version | head -n 1)"
elif command -v apt-get >/dev/null 2>&1; then
    SUDO=""
    [ "$(id -u)" -ne 0 ] && SUDO="sudo"
    $SUDO apt-get install -y octave
else
    echo "install GNU Octave (>= 6) with your package manager, then rerun" >&2
    exit 1
fi
octave-cli --quiet --eval "disp(exp(1))" >/dev/null 2>&1 || { echo "octave-cli does not run" >&2; exit 1; }
if [ -n "$HEUN_PEER_DIR" ] && { [ -f "$HEUN_PEER_DIR/HeunL.m" ] || [ -f "$HEUN_PEER_DIR/HEAD" ]; }; then
    echo "peer: $HEUN_PEER_DIR"
else
    echo "peer not set: git clone https://github.com/motygin/Heun_functions DIR; export HEUN_PEER_DIR=DIR"
fi
