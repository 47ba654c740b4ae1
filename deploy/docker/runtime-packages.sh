#!/usr/bin/env bash
# Prints the Debian packages that provide the shared libraries the given
# binaries link directly (their DT_NEEDED entries), one a line: what the
# runtime image must install (apt brings the libraries those need). Run where
# the binaries were built (the build stage), so no library is forgotten.
#
#   deploy/docker/runtime-packages.sh build/bin/reyes build/bin/reyes-server
set -euo pipefail

if [ $# -eq 0 ]; then
  echo "usage: runtime-packages.sh BINARY..." >&2
  exit 2
fi

needed=$(for binary in "$@"; do
  readelf -d "$binary" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p'
done | sort -u)
resolved=$(ldd "$@" | awk '/=> \// { print $1, $3 }' | sort -u)
for name in $needed; do
  lib=$(awk -v n="$name" '$1 == n { print $2; exit }' <<< "$resolved")
  if [ -z "$lib" ]; then
    echo "runtime-packages: $name is not found by the loader" >&2
    exit 1
  fi
  # With merged /usr a library may be registered under /lib or /usr/lib.
  real=$(readlink -f "$lib")
  owner=""
  for candidate in "$lib" "$real" "/usr$lib" "${real#/usr}"; do
    owner=$(dpkg-query -S "$candidate" 2>/dev/null | head -n1 | cut -d: -f1) && [ -n "$owner" ] && break
  done
  if [ -z "$owner" ]; then
    echo "runtime-packages: no package provides $lib" >&2
    exit 1
  fi
  echo "$owner"
done | sort -u
