# The tools' one package bootstrap, sourced by tools/test, run, fuzz,
# crosscheck and act-cost: each names what it needs, then installs what is
# missing in one go.
#
#   source "$root/tools/lib/packages.sh"
#   need cmake command -v cmake        # package, then a command that succeeds when it is there
#   need doctest-dev test -f /usr/include/doctest/doctest.h
#   install_needed tools/test          # apt-get as root, else name the packages and exit 2
need_pkgs=()
need() {
  local pkg=$1
  shift
  "$@" >/dev/null 2>&1 || need_pkgs+=("$pkg")
}
install_needed() {
  local tool=$1
  [ ${#need_pkgs[@]} -eq 0 ] && return 0
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
    echo "$tool: installing ${need_pkgs[*]}" >&2
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${need_pkgs[@]}" >/dev/null
  else
    echo "$tool: missing ${need_pkgs[*]}; install them (e.g. sudo apt-get install ${need_pkgs[*]})" >&2
    exit 2
  fi
  need_pkgs=()
}
