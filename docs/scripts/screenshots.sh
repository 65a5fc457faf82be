#!/usr/bin/env bash
# Kept for existing callers: the viewer screenshots of docs/scripts/render_pictures.sh only.
# Usage: docs/scripts/screenshots.sh [path/to/ssv]   (default build/cli/ssv)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
ssv="$(realpath "${1:-$root/build/cli/ssv}")"
SSV_PICTURES_SKIP_BENCH=1 exec bash "$root/docs/scripts/render_pictures.sh" "$(dirname "$(dirname "$ssv")")"
