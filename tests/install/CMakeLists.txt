# Installs rrsim into a scratch prefix and builds a tiny consumer with find_package(rrsim).
add_test(NAME install.find_package_consumer
         COMMAND ${CMAKE_COMMAND}
                 -DRRSIM_BUILD_DIR=${PROJECT_BINARY_DIR}
                 -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
                 -DSCENE=${PROJECT_SOURCE_DIR}/samples/paper14.yaml
                 "-DCONSUMER_CXX_FLAGS=${CMAKE_CXX_FLAGS}"  # a sanitizer build's consumer needs its runtime too
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(install.find_package_consumer PROPERTIES TIMEOUT 600)
