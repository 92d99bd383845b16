# Journals of suites and studies (tmdopt suite|study --resume): every computed evaluation and every
# finished run in SQLite (WAL mode), the replay that answers an interrupted run's points from it, and the
# identity check that refuses another configuration's or code version's journal. Knows nothing of
# physics; depends on optim/ (the harness's EvaluationLog, Result) and provenance/. Every .cpp here belongs
# to the library.
find_package(SQLite3 REQUIRED)
file(GLOB TMDOPT_journal_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tmdopt_journal STATIC ${TMDOPT_journal_SOURCES})
target_include_directories(tmdopt_journal PUBLIC ${TMDOPT_SOURCE_ROOT})
target_link_libraries(tmdopt_journal PUBLIC tmdopt_optim tmdopt_provenance PRIVATE SQLite::SQLite3)
