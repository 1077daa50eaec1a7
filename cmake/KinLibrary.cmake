# kin_library(TARGET EXPORT_NAME NAME [OUTPUT_NAME FILE] SOURCES ...): one of kin's libraries,
# built and installed alike: C++20, its headers in include/ (installed), position-independent
# code (for the Python module), kin's warnings, exported as kin::NAME.
function(kin_library target)
  cmake_parse_arguments(arg "" "EXPORT_NAME;OUTPUT_NAME" "SOURCES" ${ARGN})
  add_library(${target} ${arg_SOURCES})
  add_library(kin::${arg_EXPORT_NAME} ALIAS ${target})
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${arg_EXPORT_NAME} POSITION_INDEPENDENT_CODE ON)
  if(arg_OUTPUT_NAME)
    set_target_properties(${target} PROPERTIES OUTPUT_NAME ${arg_OUTPUT_NAME})
  endif()
  kin_set_warnings(${target})
  install(TARGETS ${target} EXPORT kinTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
