# Robot model, kinematics and Jones limits: Eigen only.
crplan_module(core PUBLIC Eigen3::Eigen)
# glibc's vector math library (part of libc6-dev on Debian) for the IK's atan2 (detail/VectorMath.hpp).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  find_library(CRPLAN_LIBMVEC mvec)
endif()
# Not with Clang (the fuzz build): Clang 14 refuses the ymm arguments of the target("avx2") versions
# ("changes the ABI"), so it gets the scalar fallback.
if(CRPLAN_LIBMVEC AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_link_libraries(crplan_core PRIVATE mvec)
  target_compile_definitions(crplan_core PRIVATE CRPLAN_HAVE_LIBMVEC)
endif()
