# Every .cpp in this folder belongs to the library: text helpers shared by optim/ and vbtmd/ (neither
# knows the other), such as the strict JSON parser and the bounded echo of values in error messages, and
# the header-only byte writer/reader (byte_buffer.hpp) that journal/ and parallel/ both build on.
file(GLOB TMDOPT_base_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tmdopt_base STATIC ${TMDOPT_base_SOURCES})
target_include_directories(tmdopt_base PUBLIC ${TMDOPT_SOURCE_ROOT})
target_link_libraries(tmdopt_base PUBLIC nlohmann_json::nlohmann_json)
