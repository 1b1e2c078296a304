# Every third-party dependency is found here, once. scripts/setup.sh installs them
# (Debian 12 package names are listed there).
find_package(PkgConfig REQUIRED)
find_package(fmt REQUIRED)
find_package(LibXml2 REQUIRED)
find_package(antlr4-runtime CONFIG REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SQLite3 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
# SLEEF: branch-free vector atan2/acos/sincos for the Dubins kernels.
pkg_check_modules(SLEEF REQUIRED IMPORTED_TARGET sleef)
# The operator server: cpp-httplib is a compiled library whose flags (its
# CPPHTTPLIB_*_SUPPORT defines) must come from pkg-config, or it links and then crashes.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
# SHA-256 of user tokens (server/users.cpp); libssl-dev comes with libcpp-httplib-dev.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_program(ANTLR4_TOOL antlr4 REQUIRED)
# DDS between processes (docs/DDS.md): the C API and idlc_generate() (cyclonedds-tools).
find_package(CycloneDDS REQUIRED)
if(CSL_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(rapidcheck CONFIG REQUIRED)
  include(GoogleTest)
endif()
if(CSL_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
