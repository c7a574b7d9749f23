# Robot model, kinematics and Jones limits: Eigen only.
crplan_module(core PUBLIC Eigen3::Eigen)
# glibc's vector math library (part of libc6-dev on Debian) for the IK's atan2 (detail/VectorMath.hpp).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  find_library(CRPLAN_LIBMVEC mvec)
endif()
if(CRPLAN_LIBMVEC)
  target_link_libraries(crplan_core PRIVATE mvec)
  target_compile_definitions(crplan_core PRIVATE CRPLAN_HAVE_LIBMVEC)
endif()
