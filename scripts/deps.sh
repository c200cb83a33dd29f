#!/usr/bin/env bash
# Installs the Debian 12 packages LPG needs to build, test and run — only those missing.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config
  libeigen3-dev libgtest-dev libbenchmark-dev
  qt6-base-dev libqt6opengl6-dev qt6-charts-dev qt6-svg-dev
  qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools linguist-qt6 qt6-translations-l10n
  fonts-dejavu-core xvfb xauth
  dpkg-dev file desktop-file-utils appstream clang-format lintian
  tzdata # QTimeZone: the fleet calendar in local time (test_fleet, lpg-cli fleet)
  poppler-utils # pdfinfo and pdftotext read the PDF report back (test_ui_reportpdf)
  python3-pandas # reads lpg-cli fleet's hourly CSV back (test_cli_fleet)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "Installing missing packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    SUDO="sudo"
  else
    echo "error: packages are missing and neither root nor sudo is available: ${missing[*]}" >&2
    exit 1
  fi
fi
$SUDO apt-get update -q
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
