# Repository-wide checks: the tree refers to nothing outside itself.
add_test(NAME repo.self_contained
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/self_contained_test.sh ${PROJECT_SOURCE_DIR})
