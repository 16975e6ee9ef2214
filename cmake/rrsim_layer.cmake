# rrsim_add_layer(NAME SOURCES ... DEPENDS ...): one library per layer,
# with its public headers under NAME/include, an alias rrsim::NAME and an install rule.
function(rrsim_add_layer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(rrsim_${name} ${ARG_SOURCES})
  add_library(rrsim::${name} ALIAS rrsim_${name})
  set_target_properties(rrsim_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(rrsim_${name} PUBLIC
      $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(rrsim_${name} PUBLIC cxx_std_20)
  target_link_libraries(rrsim_${name} PUBLIC ${ARG_PUBLIC_DEPENDS} PRIVATE ${ARG_PRIVATE_DEPENDS} $<BUILD_INTERFACE:rrsim_warnings>)
  install(TARGETS rrsim_${name} EXPORT rrsimTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
