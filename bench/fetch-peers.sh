#!/usr/bin/env bash
# Downloads the sphericart 2.0.4 wheel from PyPI (pip, no dependencies) and extracts it into
# target/peers/sphericart-2.0.4/, where bench/build.rs finds
#   target/peers/sphericart-2.0.4/sphericart/lib/libsphericart.so
#   target/peers/sphericart-2.0.4/sphericart/include/sphericart.h
# (the wheel's own layout, kept whole: the .so finds its bundled libgomp through
# $ORIGIN/../../sphericart.libs). Nothing here is committed. sphrs comes from crates.io as an
# ordinary dependency of bench/Cargo.toml. Idempotent: does nothing when already extracted.
#
# DirectXMath (Microsoft, MIT licence; the peer XMSHEvalDirection) is on no package registry,
# so nothing is downloaded for it: this script only says whether bench/build.rs will find a
# source tree of it, at $DIRECTXMATH_DIR if set, else at target/peers/DirectXMath (a tree
# with Inc/DirectXMath.h and SHMath/DirectXSH.cpp, e.g. a checkout of
# https://github.com/microsoft/DirectXMath copied there by hand). Without one, the bench
# runs without that peer. None of its source is committed to this repository.
set -euo pipefail
cd "$(dirname "$0")/.."

DXM=${DIRECTXMATH_DIR:-target/peers/DirectXMath}
if [[ -f $DXM/Inc/DirectXMath.h && -f $DXM/SHMath/DirectXSH.cpp ]]; then
    echo "DirectXMath source tree: $DXM"
else
    echo "DirectXMath: no source tree at $DXM (set DIRECTXMATH_DIR, or put one in" \
        "target/peers/DirectXMath); benchmarking without XMSHEvalDirection"
fi

VERSION=2.0.4
DEST=target/peers/sphericart-$VERSION
LIB=$DEST/sphericart/lib/libsphericart.so
HDR=$DEST/sphericart/include/sphericart.h

if [[ -f $LIB && -f $HDR && ${1:-} != --force ]]; then
    echo "sphericart $VERSION already in $DEST"
    exit 0
fi

PY=${PYTHON:-python3}
DL=target/peers/download
rm -rf "$DL" "$DEST"
mkdir -p "$DL" "$DEST"
echo "pip download sphericart==$VERSION (wheel only, no dependencies)"
"$PY" -m pip download --quiet --no-deps --only-binary=:all: "sphericart==$VERSION" -d "$DL"
WHEEL=$(ls "$DL"/sphericart-"$VERSION"-*.whl | head -n1)
echo "extracting $(basename "$WHEEL")"
"$PY" -m zipfile -e "$WHEEL" "$DEST"
if [[ ! -f $LIB || ! -f $HDR ]]; then
    echo "fetch-peers: $LIB or $HDR missing from the wheel" >&2
    exit 1
fi
echo "sphericart $VERSION: $LIB"
