# tests/api: the library API (api/api.hpp, docs/api.md) as a C++ user calls it.
teamtask_test(test_api SOURCES api_test.cpp LIBS teamtask_api teamtask_io)
