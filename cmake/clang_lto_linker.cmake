# Link-time optimisation with clang: on with lld, off without it.
#
# With LTO on, the libraries hold LLVM bitcode, and every program linking them must read it,
# including those that turn LTO off for their own code (the tests do). GNU ld reads bitcode
# only through LLVM's plugin, which clang's driver loads on -flto links alone, so such a
# program would fail to link; lld reads bitcode itself, on every link. (gcc's driver always
# loads its own plugin, so gcc needs none of this.)
#
# The check compiles to bitcode and links with LTO off (-fno-lto after the -flto that
# CMAKE_REQUIRED_FLAGS also puts on the link line), as a test program links. It fails with
# GNU ld, and with an lld older than clang that cannot read its bitcode.
include(CheckCXXSourceCompiles)
include(CMakePushCheckState)

cmake_push_check_state(RESET)
set(CMAKE_REQUIRED_FLAGS "${CMAKE_CXX_COMPILE_OPTIONS_IPO}")
list(JOIN CMAKE_REQUIRED_FLAGS " " CMAKE_REQUIRED_FLAGS)
set(CMAKE_REQUIRED_LINK_OPTIONS -fuse-ld=lld -fno-lto)
set(CMAKE_REQUIRED_QUIET ON)
check_cxx_source_compiles("int main() { return 0; }" MEDEA_LLD_READS_BITCODE)
cmake_pop_check_state()

if(MEDEA_LLD_READS_BITCODE)
  add_link_options(-fuse-ld=lld)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
  message(STATUS "clang: link-time optimisation on, linking with lld")
else()
  message(STATUS "clang: link-time optimisation off: lld is missing or cannot read this "
                 "clang's bitcode (Debian: apt install lld)")
  # Checked again at the next configure, so that installing lld is enough.
  unset(MEDEA_LLD_READS_BITCODE CACHE)
endif()
