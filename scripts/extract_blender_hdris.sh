#!/usr/bin/env bash
# Extracts the eight HDR environment maps shipped in Debian's blender-data package into a folder (DESIGN §2).
#
# Usage: scripts/extract_blender_hdris.sh [DIR]
#   DIR defaults to $HAIRSHADE_HDRI_DIR, else $HOME/.cache/hairshade/hdri. The tests look in the same place.
#
# The maps (city, courtyard, forest, interior, night, studio, sunrise, sunset; 1024x512 float EXR) are
# Poly Haven (formerly HDRI Haven) HDRIs by Greg Zaal, released under CC0 (public domain): Debian's
# blender-data 3.4.1 ships them with a license.txt beside them that says "All HDRIs are licenses as CC0"
# (sic), and the package's copyright file carries the CC0-1.0 text. The maps are not part of this
# repository: this script fetches the package with `apt-get download` (no Blender install) and unpacks it
# with `dpkg -x`, copies the maps and that license.txt into DIR, and does nothing when all eight are there.
set -euo pipefail

readonly maps=(city courtyard forest interior night studio sunrise sunset)
readonly package=blender-data
readonly world_dir=usr/share/blender/datafiles/studiolights/world

dir="${1:-${HAIRSHADE_HDRI_DIR:-$HOME/.cache/hairshade/hdri}}"

fail() {
    echo "extract_blender_hdris: $*" >&2
    exit 1
}

# The names of the eight maps that are not (as non-empty files) in folder $1.
missing_maps() {
    local name
    for name in "${maps[@]}"; do [[ -s "$1/$name.exr" ]] || echo "$name"; done
}

report() {
    local name
    echo "extract_blender_hdris: the ${#maps[@]} maps are in $dir:"
    for name in "${maps[@]}"; do
        printf '  %-14s %9s bytes\n' "$name.exr" "$(stat -c %s "$dir/$name.exr")"
    done
}

command -v apt-get >/dev/null || fail "apt-get not found (a Debian or Ubuntu system is needed)"
command -v dpkg >/dev/null || fail "dpkg not found"

mkdir -p "$dir" || fail "cannot create '$dir'"
if [[ -z "$(missing_maps "$dir")" ]]; then
    echo "extract_blender_hdris: already present, nothing to do"
    report
    exit 0
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# apt-get download writes into the current directory; as root it drops privileges to _apt, which
# must be able to write there.
chmod 0777 "$work"
if ! apt-cache show "$package" >/dev/null 2>&1; then
    fail "package '$package' is not known to apt (run 'apt-get update' first; it is in Debian main)"
fi
echo "extract_blender_hdris: downloading $package (about 31 MB) into $work"
if ! (cd "$work" && apt-get download -q "$package" >"$work/download.log" 2>&1); then
    sed 's/^/  /' "$work/download.log" >&2
    fail "'apt-get download $package' failed (no network, or the package lists are stale: try 'apt-get update')"
fi
deb=("$work"/"$package"_*.deb)
[[ -f "${deb[0]}" ]] || fail "apt-get download left no .deb in $work"

dpkg -x "${deb[0]}" "$work/root" || fail "dpkg -x ${deb[0]} failed"
source_dir="$work/root/$world_dir"
[[ -d "$source_dir" ]] || fail "the package has no $world_dir (its layout changed?)"
absent="$(missing_maps "$source_dir")"
[[ -z "$absent" ]] || fail "the package lacks $(echo $absent) in $world_dir"

for name in "${maps[@]}"; do
    cp "$source_dir/$name.exr" "$dir/" || fail "cannot copy $name.exr into '$dir'"
done
if [[ -f "$source_dir/license.txt" ]]; then cp "$source_dir/license.txt" "$dir/LICENSE-blender-hdris.txt"; fi
absent="$(missing_maps "$dir")"
[[ -z "$absent" ]] || fail "$(echo $absent) did not arrive in '$dir'"
report
