# whirl::study: a study run (model + study settings -> system -> analyses -> Results), the
# registration of the built-in analyses, and the comparison of runs (whirl compare).
file(GLOB_RECURSE WHIRL_STUDY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
whirl_add_library(study SOURCES ${WHIRL_STUDY_SOURCES} PUBLIC_LIBS whirl_io)
target_compile_definitions(whirl_study PRIVATE WHIRL_VERSION="${PROJECT_VERSION}")
