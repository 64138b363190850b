# slamsim_require_package(<Package> DEBIAN <debian-package> [find_package arguments...])
#
# find_package() with a message a new user can act on: when the package is missing, the error
# names the Debian package that provides it (and ci/install-deps.sh, which installs them all)
# instead of CMake's search-path report.
function(slamsim_require_package package)
  cmake_parse_arguments(ARG "" "DEBIAN" "" ${ARGN})
  find_package(${package} ${ARG_UNPARSED_ARGUMENTS} QUIET)
  if(NOT ${package}_FOUND)
    message(FATAL_ERROR
      "slamsim needs ${package}, which was not found. On Debian 12 install it with\n"
      "  sudo apt-get install ${ARG_DEBIAN}\n"
      "or install every dependency at once with\n"
      "  bash ci/install-deps.sh")
  endif()
endfunction()
