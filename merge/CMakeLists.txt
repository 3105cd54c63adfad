add_library(plaster_merge
  strain_energy.cpp
  conjugate_gradient.cpp
  merge.cpp)
target_link_libraries(plaster_merge PUBLIC plaster_core)
# GaussLanes (8-double vectors) are passed by value only between functions internal to
# strain_energy.cpp, so GCC's note that their ABI differs without AVX-512 does not apply.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(plaster_merge PRIVATE -Wno-psabi)
endif()
# GCC turns the short copy loops of the Gauss-point state (1.2 kB per evaluation) into memcpy
# calls, which cost more than the copies: merge_bench's median was 4% slower with them.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(plaster_merge PRIVATE -fno-tree-loop-distribute-patterns)
endif()
