# Source from any folder: puts the built adaptive_locomanip package on the ROS paths.
_al_root="$(cd "$(dirname "${BASH_SOURCE[0]:-$0}")/.." && pwd)"
if [ ! -f "$_al_root/.ws/devel/setup.bash" ]; then
  echo "adaptive_locomanip: not built yet, run 'make build' in $_al_root" >&2
else
  # shellcheck disable=SC1091
  source "$_al_root/.ws/devel/setup.bash"
fi
unset _al_root
