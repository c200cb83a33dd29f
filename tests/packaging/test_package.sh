#!/usr/bin/env bash
# Packaging test: the desktop file and the AppStream metainfo validate; CPack builds the .deb;
# lintian (Debian's package checker) reports no error and no warning on it; the .deb unpacked
# into a scratch directory (dpkg -x) runs its lpg-cli on an installed example.
# Usage: test_package.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$1
build=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

desktop-file-validate "$src/packaging/org.lpgnrmm.lpg.desktop"
appstreamcli validate --no-net --pedantic "$src/packaging/org.lpgnrmm.lpg.metainfo.xml" ||
  appstreamcli validate --no-net "$src/packaging/org.lpgnrmm.lpg.metainfo.xml"

(cd "$build" && cpack -G DEB -B "$scratch/pkg" >"$scratch/cpack.log" 2>&1) || { cat "$scratch/cpack.log"; exit 1; }
deb=$(ls "$scratch"/pkg/*.deb)
echo "built $(basename "$deb")"
dpkg-deb --info "$deb" | grep -E "Package|Version|Section|Depends" 
dpkg-deb --field "$deb" Section | grep -qx science
dpkg-deb --field "$deb" Depends | grep -q libqt6core6

# Debian's own checks: any E: (error) or W: (warning) line fails the test; I: and the like
# are printed only.
if command -v lintian >/dev/null 2>&1; then
  lintian --fail-on none "$deb" >"$scratch/lintian.log" 2>&1 || { cat "$scratch/lintian.log"; exit 1; }
  cat "$scratch/lintian.log"
  if grep -qE '^[EW]: ' "$scratch/lintian.log"; then
    echo "lintian reports errors or warnings on $(basename "$deb")"
    exit 1
  fi
  echo "lintian: no errors, no warnings"
else
  echo "SKIPPED the lintian check: lintian is not installed (scripts/deps.sh installs it)"
fi

dpkg -x "$deb" "$scratch/root"
root="$scratch/root/usr"
for f in bin/lpg-cli share/lpg/machines/material_handler_35t.json share/lpg/examples/material_handler_cycle.lpg.json \
         share/man/man1/lpg-cli.1.gz share/doc/lpg/model.md \
         share/doc/lpg/copyright share/doc/lpg/changelog.gz; do
  [ -e "$root/$f" ] || { echo "missing in the package: $f"; exit 1; }
done
# The changelog's version is the package's.
version=$(dpkg-deb --field "$deb" Version)
zcat "$root/share/doc/lpg/changelog.gz" | head -n 1 | grep -qF "lpg ($version) " ||
  { echo "the changelog's first entry is not version $version"; exit 1; }
if [ -e "$build/bin/lpg" ]; then
  [ -x "$root/bin/lpg" ] || { echo "missing in the package: bin/lpg"; exit 1; }
  # The desktop integration comes with the GUI (a CLI-only build has none).
  for f in share/applications/org.lpgnrmm.lpg.desktop share/metainfo/org.lpgnrmm.lpg.metainfo.xml \
           share/icons/hicolor/scalable/apps/org.lpgnrmm.lpg.svg share/mime/packages/org.lpgnrmm.lpg.xml; do
    [ -e "$root/$f" ] || { echo "missing in the package: $f"; exit 1; }
  done
  [ -e "$root/share/man/man1/lpg.1.gz" ] || { echo "missing in the package: share/man/man1/lpg.1.gz"; exit 1; }
  # The German translation, LPG's and Qt's own.
  for f in share/lpg/translations/lpg_de.qm share/lpg/translations/qtbase_de.qm; do
    [ -s "$root/$f" ] || { echo "missing in the package: $f"; exit 1; }
  done
  QT_QPA_PLATFORM=offscreen "$root/bin/lpg" --version | grep -q "LPG"
fi
# The unpacked program finds its data next to itself (no LPG_DATA_DIR).
unset LPG_DATA_DIR
"$root/bin/lpg-cli" --version
"$root/bin/lpg-cli" run "$root/share/lpg/examples/material_handler_cycle.lpg.json" --csv "$scratch/out.csv" -q
head -c 60 "$scratch/out.csv"; echo
rows=$(wc -l < "$scratch/out.csv")
# 3112 samples (31.101 s at 0.01 s) plus the header.
[ "$rows" -eq 3113 ] || { echo "unexpected row count $rows"; exit 1; }
echo "package OK"
