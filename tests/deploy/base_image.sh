# Sourced by the container tests (tests/deploy/test_container.sh, tests/package/deb.sh): the Debian 12 base
# image, debootstrapped from the archive apt already uses (no registry here), built only when missing.
#   contimo_base_image IMAGE   sets built_base=1 when it built IMAGE (the caller removes it at exit);
#                              returns 1, with the tail of the log, when it cannot be built
contimo_base_image() {
  local base=$1 mirror rootfs log
  built_base=0
  podman image exists "$base" && return 0
  mirror=$(awk '/^URIs:/ {print $2; exit}' /etc/apt/sources.list.d/debian.sources 2>/dev/null)
  [[ -n $mirror ]] || mirror=$(awk '$1 == "deb" && $2 !~ /security/ {print $2; exit}' /etc/apt/sources.list 2>/dev/null)
  mirror=${mirror:-http://deb.debian.org/debian}
  rootfs=$(mktemp -d /tmp/contimo-rootfs.XXXXXX)
  log=$(mktemp /tmp/contimo-debootstrap.XXXXXX)
  printf '[base] building %s from %s (debootstrap, ~35 s)\n' "$base" "$mirror"
  if debootstrap --variant=minbase bookworm "$rootfs" "$mirror" >"$log" 2>&1 &&
     tar -C "$rootfs" -c . | podman import - "$base" >/dev/null; then
    built_base=1
  else
    tail -5 "$log"
  fi
  rm -rf "$rootfs" "$log"
  [[ $built_base == 1 ]]
}
