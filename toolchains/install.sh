#!/usr/bin/env bash
# Install the cross toolchains that `cargo run --release` uses to put both platforms into every
# FMU, at pinned versions. Idempotent: does nothing when everything is already there.
#
#   bash toolchains/install.sh
#
# - win64: Debian's Rust 1.96 (rustc-web, cargo-web) with the std source of exactly that compiler
#   (rust-web-src, for -Zbuild-std), mingw-w64's gcc as the linker, and Wine to test the DLL.
#   Debian 12 (bookworm) packages; needs root (or sudo) for apt-get.
# - aarch64-linux (FMI 3.0 archives): the same Debian Rust builds std for aarch64 (-Zbuild-std),
#   zig links it for glibc 2.17; qemu-user (7.2) and the aarch64 glibc (libc6-arm64-cross, the
#   loader and libc that `qemu-aarch64 -L /usr/aarch64-linux-gnu` gives the test host) run it.
# - linux64 for glibc 2.17: zig and cargo-zigbuild from PyPI, in the venv .toolchains/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

APT_PINNED=(
    rustc-web=1.96.0+dfsg1-1~deb12u2
    cargo-web=1.96.0+dfsg1-1~deb12u2
    rust-web-src=1.96.0+dfsg1-1~deb12u2
    gcc-mingw-w64-x86-64=12.2.0-14+25.2
    wine64=8.0~repack-4
    qemu-user=1:7.2+dfsg-7+deb12u18+b3
    libc6-arm64-cross=2.36-8cross1
)

need=()
for p in "${APT_PINNED[@]}"; do
    name="${p%%=*}"
    want="${p#*=}"
    have="$(dpkg-query -W -f='${Version}' "$name" 2>/dev/null || true)"
    [ "$have" = "$want" ] || need+=("$p")
done
if [ "${#need[@]}" -gt 0 ]; then
    if ! command -v apt-get >/dev/null; then
        echo "toolchains: apt-get not found; install on a Debian 12 machine: ${need[*]}" >&2
        exit 1
    fi
    sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    echo "toolchains: installing ${need[*]}" >&2
    $sudo apt-get update -q >/dev/null
    if ! $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q "${need[@]}" >/dev/null; then
        # A security update can replace a pinned version in the archive: take the current one
        # and say so (the FMUs are then built with that version).
        echo "toolchains: warning: a pinned version is gone from the archive; installing the" \
             "current versions of ${need[*]%%=*}" >&2
        $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q "${need[@]%%=*}" >/dev/null
    fi
fi

venv="$root/.toolchains"
req="$root/toolchains/requirements.txt"
stamp="$venv/.requirements.sha256"
want="$(sha256sum "$req" | cut -d' ' -f1)"
if [ ! -x "$venv/bin/cargo-zigbuild" ] || [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
    echo "toolchains: creating $venv (zig, cargo-zigbuild)" >&2
    rm -rf "$venv"
    "${PYTHON:-python3}" -m venv "$venv"
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check -r "$req"
    echo "$want" > "$stamp"
fi
echo "toolchains: ready (win64: Debian Rust 1.96 + mingw-w64 + Wine; linux64: zig in $venv;" \
     "aarch64-linux: Debian Rust 1.96 + zig, qemu-user)" >&2
