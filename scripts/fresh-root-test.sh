#!/usr/bin/env bash
# Runs the README's test command (bash scripts/test.sh) the way a new user would: inside a fresh
# Debian bookworm root with nothing installed but what debootstrap's minbase gives, so a test
# that leans on a package only a developer's machine has fails here. CI runs it (.ci/run).
#
#   scripts/fresh-root-test.sh [-- ARGS FOR test.sh]
#
# Needs root (debootstrap, chroot, mount) and the network to Debian's mirror. The project goes
# in as a clone of the checkout's HEAD (what is committed is what is tested), with ../shared
# beside it when it exists. The bare root (before any of the project's packages) may be cached
# as a tarball in $INKFIN_FRESH_ROOT_CACHE (default /var/cache/inkfin); set it to an empty
# string to debootstrap every time. Everything made is removed at the end, on failure too.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
shared="$repo/../shared"
cache_dir=${INKFIN_FRESH_ROOT_CACHE-/var/cache/inkfin}
[[ "${1:-}" == "--" ]] && shift

if [[ $(id -u) -ne 0 ]]; then
  echo "fresh-root-test: error: needs root (debootstrap, chroot and mount)" >&2
  exit 1
fi
if ! command -v debootstrap >/dev/null; then
  echo "fresh-root-test: installing debootstrap"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends debootstrap >/dev/null
fi

# The host's own Debian mirror (deb822 sources first, then the one-line form).
mirror=$(grep -h '^URIs:' /etc/apt/sources.list.d/*.sources 2>/dev/null | awk '{print $2}' |
         grep -v security | head -n 1 || true)
[[ -n "$mirror" ]] || mirror=$(grep -h '^deb ' /etc/apt/sources.list 2>/dev/null | awk '{print $2}' | head -n 1 || true)
mirror=${mirror:-http://deb.debian.org/debian}

# On disk, not under /tmp: the build inside takes a few GB.
work=$(mktemp -d /var/tmp/inkfin-fresh-root.XXXXXX)
target="$work/root"
mounted=()

cleanup() {
  local status=$?
  # Unmount in reverse order; remove the tree only when nothing is mounted inside it any more
  # (an rm -rf through a live bind of /dev would delete the host's device nodes).
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do
    umount -l "${mounted[i]}" 2>/dev/null || umount -R -l "${mounted[i]}" 2>/dev/null || true
  done
  if grep -q " $work" /proc/self/mounts; then
    echo "fresh-root-test: warning: $work still has mounts; left in place" >&2
  else
    rm -rf --one-file-system "$work"
  fi
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

tarball="$cache_dir/bookworm-minbase.tar"
if [[ -n "$cache_dir" && -s "$tarball" ]]; then
  echo "fresh-root-test: bare bookworm root from the cache ($tarball)"
  mkdir -p "$target"
  tar -xf "$tarball" -C "$target"
else
  echo "fresh-root-test: debootstrap --variant=minbase bookworm from $mirror"
  debootstrap --variant=minbase bookworm "$target" "$mirror" >"$work/debootstrap.log" 2>&1 ||
    { tail -n 20 "$work/debootstrap.log" >&2; exit 2; }
  if [[ -n "$cache_dir" ]]; then
    # Cached as debootstrap left it: nothing of the project is in it yet.
    mkdir -p "$cache_dir"
    tar -cf "$tarball.part" -C "$target" . && mv "$tarball.part" "$tarball"
  fi
fi

# What the host uses to reach Debian: the sources, their apt settings and name resolution.
cp -L /etc/resolv.conf "$target/etc/resolv.conf"
rm -f "$target/etc/apt/sources.list"
cp -a /etc/apt/sources.list.d/*.sources "$target/etc/apt/sources.list.d/" 2>/dev/null || true
[[ -f /etc/apt/sources.list ]] && cp /etc/apt/sources.list "$target/etc/apt/sources.list"
for conf in /etc/apt/apt.conf.d/*; do
  case "$(basename "$conf")" in
    *proxy* | *artifact* | *Check* | *no-dep11*) cp "$conf" "$target/etc/apt/apt.conf.d/" ;;
  esac
done

mount -t proc proc "$target/proc" && mounted+=("$target/proc")
mount --bind /dev "$target/dev" && mounted+=("$target/dev")
mount -t tmpfs -o size=8g tmpfs "$target/tmp" && mounted+=("$target/tmp")

# The project as committed, and the shared test data beside it.
mkdir -p "$target/work"
git clone --quiet --no-hardlinks "$repo" "$target/work/main"
git -C "$target/work/main" checkout --quiet "$(git -C "$repo" rev-parse HEAD)"
[[ -d "$shared" ]] && cp -a "$shared" "$target/work/shared"

echo "fresh-root-test: bash scripts/test.sh $* in the fresh root"
chroot "$target" /usr/bin/env -i HOME=/root LANG=C.UTF-8 TERM=dumb \
  PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
  bash -c 'cd /work/main && bash scripts/test.sh "$@"' test.sh "$@"
echo "fresh-root-test: passed in a fresh bookworm root"
