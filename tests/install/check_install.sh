#!/usr/bin/env bash
# Installs a build tree into a fresh prefix, checks the installed CLI, then configures,
# builds and runs tests/install/consumer against the installed package with
# find_package(enskog). usage: check_install.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
for f in bin/enskog lib/libenskog.a include/enskog/core/system.hpp include/enskog/core/version.hpp \
         lib/cmake/enskog/enskogConfig.cmake lib/cmake/enskog/enskogTargets.cmake; do
  [[ -e "$work/prefix/$f" ]] || { echo "not installed: $f"; exit 1; }
done
"$work/prefix/bin/enskog" --version
# The Python module, where the build has one (ENSKOG_BUILD_PYTHON).
if [[ -d "$build/python" ]]; then
  site="$work/prefix/lib/python3/dist-packages"
  ls "$site"/enskog*.so > /dev/null || { echo "not installed: the Python module under $site"; exit 1; }
  PYTHONPATH="$site" /usr/bin/python3 -c 'import enskog, sys; print("python module", enskog.__version__, enskog.__file__)' |
    grep -q "$site" || { echo "the installed Python module does not import from $site"; exit 1; }
fi
"$work/prefix/bin/enskog" --help > /dev/null
cmake -S "$here/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_CXX_COMPILER="${CXX:-g++}" > "$work/configure.log"
cmake --build "$work/consumer" > "$work/build.log"
"$work/consumer/consumer" "$work/run"
