# FindGiNaC: Debian ships GiNaC and CLN with pkg-config files only. This wraps them as imported
# targets GiNaC::GiNaC (which links CLN::CLN).
find_package(PkgConfig REQUIRED)
pkg_check_modules(PC_GINAC QUIET ginac)
pkg_check_modules(PC_CLN QUIET cln)

find_path(GiNaC_INCLUDE_DIR ginac/ginac.h HINTS ${PC_GINAC_INCLUDE_DIRS})
find_library(GiNaC_LIBRARY NAMES ginac HINTS ${PC_GINAC_LIBRARY_DIRS})
find_path(CLN_INCLUDE_DIR cln/cln.h HINTS ${PC_CLN_INCLUDE_DIRS})
find_library(CLN_LIBRARY NAMES cln HINTS ${PC_CLN_LIBRARY_DIRS})
set(GiNaC_VERSION ${PC_GINAC_VERSION})

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(GiNaC
  REQUIRED_VARS GiNaC_LIBRARY GiNaC_INCLUDE_DIR CLN_LIBRARY CLN_INCLUDE_DIR
  VERSION_VAR GiNaC_VERSION)

if(GiNaC_FOUND AND NOT TARGET GiNaC::GiNaC)
  add_library(CLN::CLN UNKNOWN IMPORTED)
  set_target_properties(CLN::CLN PROPERTIES IMPORTED_LOCATION ${CLN_LIBRARY}
                        INTERFACE_INCLUDE_DIRECTORIES ${CLN_INCLUDE_DIR})
  add_library(GiNaC::GiNaC UNKNOWN IMPORTED)
  set_target_properties(GiNaC::GiNaC PROPERTIES IMPORTED_LOCATION ${GiNaC_LIBRARY}
                        INTERFACE_INCLUDE_DIRECTORIES ${GiNaC_INCLUDE_DIR}
                        INTERFACE_LINK_LIBRARIES CLN::CLN)
endif()
mark_as_advanced(GiNaC_INCLUDE_DIR GiNaC_LIBRARY CLN_INCLUDE_DIR CLN_LIBRARY)
