#!/usr/bin/env bash
# A Debian root with Debian's own FreeCAD, for running the suites on another
# FreeCAD version than the host's.
#
#   scripts/freecad_root.sh ensure SUITE          build the root once (debootstrap +
#                                                 apt-get), print its folder
#   scripts/freecad_root.sh run SUITE CMD...      run CMD inside it (building it
#                                                 first if needed), the checkout
#                                                 bound at the same path
#
# SUITE is a Debian suite: trixie (FreeCAD 1.0) or sid (FreeCAD 1.1).  Roots
# live in $EULER_ROOTS (default /var/cache/euler-fillet/roots), outside the
# checkout, and are reused; a root counts as built only once its stamp file
# is written, so an interrupted build is started again.
set -euo pipefail

ROOTS="${EULER_ROOTS:-/var/cache/euler-fillet/roots}"
MIRROR="${EULER_MIRROR:-http://deb.debian.org/debian}"
CHECKOUT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
PACKAGES=(freecad python3-numpy python3-pytest python3-hypothesis python3-matplotlib
          xvfb xauth make procps git)
STAMP=.euler-root-ready

die() { echo "freecad_root: $*" >&2; exit 1; }

[ "$(id -u)" = 0 ] || die "needs root (debootstrap, chroot and mounts)"
[ $# -ge 2 ] || die "usage: $0 ensure|run SUITE [CMD...]"
action=$1 suite=$2; shift 2
case "$suite" in trixie|sid) ;; *) die "unknown suite '$suite' (trixie or sid)";; esac
root="$ROOTS/$suite"
# FreeCAD's style sheets draw check marks from SVG images: without Qt's SVG image
# plugin (not pulled in by sid's freecad) every check box is drawn empty.
case "$suite" in sid) PACKAGES+=(qt6-svg-plugins);; trixie) PACKAGES+=(libqt5svg5);; esac

# apt inside the root: sid's index here can be past its Valid-Until date.
APT_OPTS=(-o Acquire::Check-Valid-Until=false -o DPkg::Lock::Timeout=600 -o Acquire::Retries=3)

# The shared real-profile corpus of tests/corpus ($EULER_CORPUS, else
# shared/realworld-corpus in the checkout's parent or an ancestor of it), if any.
corpus_folder() {
  if [ -n "${EULER_CORPUS:-}" ]; then
    [ -d "$EULER_CORPUS" ] && (cd "$EULER_CORPUS" && pwd)
    return 0
  fi
  local dir
  dir="$(dirname "$CHECKOUT")"
  while :; do
    [ -d "$dir/shared/realworld-corpus" ] && { echo "$dir/shared/realworld-corpus"; return 0; }
    [ "$dir" = / ] && return 0
    dir="$(dirname "$dir")"
  done
}

# Mounts are made in a private mount namespace (unshare), so they vanish with
# the command, and runs in several checkouts can share one root.  The corpus is
# bound read-only at its own path, where tests/corpus looks for it.
mount_all() {
  mount -t proc proc "$root/proc"
  mount --rbind /dev "$root/dev"
  mkdir -p "$root$CHECKOUT"
  mount --bind "$CHECKOUT" "$root$CHECKOUT"
  local corpus
  corpus="$(corpus_folder)"
  if [ -n "$corpus" ]; then
    mkdir -p "$root$corpus"
    mount --bind -o ro "$corpus" "$root$corpus"
  fi
  cp -L /etc/resolv.conf "$root/etc/resolv.conf" 2>/dev/null || true
}

# HOME inside the root is per checkout: FreeCAD's user folders (and the Mod
# link that `make install` writes there) belong to this version and checkout.
in_root() {
  local home="/root/homes/$(printf %s "$CHECKOUT" | tr -c 'A-Za-z0-9\n' _)"
  mkdir -p "$root$home"
  local pass=() name
  for name in CI HYPOTHESIS_PROFILE PYTEST_ARGS EULER_GUI_PYTEST_ARGS EULER_CORPUS; do
    [ -n "${!name:-}" ] && pass+=("$name=${!name}")
  done
  chroot "$root" env -i PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    HOME="$home" LANG=C.UTF-8 DEBIAN_FRONTEND=noninteractive QTWEBENGINE_DISABLE_SANDBOX=1 \
    "${pass[@]}" bash -c 'cd "$0" && exec "$@"' "$CHECKOUT" "$@"
}

build() {
  command -v debootstrap >/dev/null || die "debootstrap is missing (make setup installs it)"
  echo "freecad_root: building $root (debootstrap $suite, then apt-get install freecad)" >&2
  rm -rf "$root"
  mkdir -p "$ROOTS"
  debootstrap --variant=minbase "$suite" "$root" "$MIRROR" >"$ROOTS/$suite.debootstrap.log" 2>&1 \
    || { tail -20 "$ROOTS/$suite.debootstrap.log" >&2; die "debootstrap $suite failed"; }
  echo "deb $MIRROR $suite main" >"$root/etc/apt/sources.list"
  unshare --mount --propagation private -- "$0" _install "$suite"
}

# The stamp holds FreeCAD's version, then the package list: a root built with
# another list gets the missing packages installed, not a rebuild.
ensure() {
  if [ ! -f "$root/$STAMP" ]; then
    build
  elif [ "$(sed -n 2p "$root/$STAMP")" != "${PACKAGES[*]}" ]; then
    echo "freecad_root: installing the missing packages in $root" >&2
    unshare --mount --propagation private -- "$0" _install "$suite"
  fi
}

case "$action" in
  ensure)
    ensure
    echo "$root"
    ;;
  run)
    [ $# -ge 1 ] || die "run: no command"
    ensure
    exec unshare --mount --propagation private -- "$0" _run "$suite" "$@"
    ;;
  _install)   # inside the namespace
    mount_all
    chroot "$root" env DEBIAN_FRONTEND=noninteractive apt-get "${APT_OPTS[@]}" update -q >&2
    chroot "$root" env DEBIAN_FRONTEND=noninteractive apt-get "${APT_OPTS[@]}" install -y -q \
      --no-install-recommends "${PACKAGES[@]}" >"$ROOTS/$suite.apt.log" 2>&1 \
      || { tail -20 "$ROOTS/$suite.apt.log" >&2; die "apt-get install in $suite failed"; }
    chroot "$root" apt-get clean
    { chroot "$root" dpkg-query -W -f='${Version}\n' freecad; echo "${PACKAGES[*]}"; } >"$root/$STAMP"
    ;;
  _run)       # inside the namespace
    mount_all
    in_root "$@"
    ;;
  *) die "unknown action '$action' (ensure or run)";;
esac
