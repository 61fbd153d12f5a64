# vofleet._core: the pybind11 module, one small file per area, in the folders of the library
# each binds (control/ for vofleet::control, sim/ for vofleet::vofleet); module.cpp assembles it.
find_package(Python 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)
file(GLOB VOFLEET_BINDING_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/control/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp)
pybind11_add_module(_core ${VOFLEET_BINDING_SOURCES})
target_include_directories(_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(_core PRIVATE vofleet::vofleet)
target_compile_definitions(_core PRIVATE VOFLEET_VERSION_STRING="${PROJECT_VERSION}")
vofleet_warnings(_core)
install(TARGETS _core LIBRARY DESTINATION vofleet COMPONENT python)
