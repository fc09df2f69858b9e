# The rotornoise library: one static library, one folder per module.
file(GLOB ROTORNOISE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/geometry/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/kinematics/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/flight/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/aero/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/acoustics/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/metrics/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/backends/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/backends/reference/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/backends/cpu/*.cpp)

configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in
               ${PROJECT_BINARY_DIR}/generated/rotornoise/core/version.hpp @ONLY)

add_library(rotornoise STATIC ${ROTORNOISE_SOURCES})
target_include_directories(rotornoise
  PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/generated
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rotornoise
  PUBLIC Eigen3::Eigen
  PRIVATE rotornoise_warnings nlohmann_json::nlohmann_json)
# toml++ in header-only mode (Debian's CMake target links its shared library),
# so that a build folder carried to another machine needs no toml++ there.
target_include_directories(rotornoise PRIVATE
  $<TARGET_PROPERTY:tomlplusplus::tomlplusplus,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(rotornoise PRIVATE TOML_HEADER_ONLY=1)
target_compile_definitions(rotornoise PUBLIC ROTORNOISE_HAVE_CPU_BACKEND)
if(ROTORNOISE_ENABLE_OPENMP)
  target_link_libraries(rotornoise PUBLIC OpenMP::OpenMP_CXX)
endif()

if(ROTORNOISE_ENABLE_CUDA)
  file(GLOB ROTORNOISE_CUDA_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/backends/cuda/*.cu
    ${CMAKE_CURRENT_SOURCE_DIR}/backends/cuda/*.cpp)
  add_library(rotornoise_cuda STATIC ${ROTORNOISE_CUDA_SOURCES})
  target_include_directories(rotornoise_cuda
    PUBLIC ${PROJECT_SOURCE_DIR}/include
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(rotornoise_cuda PRIVATE rotornoise_warnings CUDA::cusolver)
  if(ROTORNOISE_ENABLE_OPENMP)
    # For its host-only .cpp files (host_staging.cpp): the flags apply to C++ only.
    target_link_libraries(rotornoise_cuda PRIVATE OpenMP::OpenMP_CXX)
  endif()
  set_target_properties(rotornoise_cuda PROPERTIES CUDA_SEPARABLE_COMPILATION OFF
                                                   POSITION_INDEPENDENT_CODE ON)
  target_compile_definitions(rotornoise_cuda PUBLIC ROTORNOISE_HAVE_CUDA_BACKEND)
  if(ROTORNOISE_NCCL_INCLUDE_DIR AND ROTORNOISE_NCCL_LIBRARY)
    message(STATUS "NCCL: ${ROTORNOISE_NCCL_LIBRARY} (multi-GPU Biot-Savart)")
    target_include_directories(rotornoise_cuda PRIVATE ${ROTORNOISE_NCCL_INCLUDE_DIR})
    target_link_libraries(rotornoise_cuda PRIVATE ${ROTORNOISE_NCCL_LIBRARY})
    target_compile_definitions(rotornoise_cuda PRIVATE ROTORNOISE_HAVE_NCCL)
  else()
    message(STATUS "NCCL not found: rotornoise run --gpus will say so")
  endif()
  target_link_libraries(rotornoise PUBLIC rotornoise_cuda)
endif()
