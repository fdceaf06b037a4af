# A C project that uses the installed library through CMake only:
#   cmake -S c-examples/cmake -B build -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build
# (PREFIX as given to scripts/install-c-library.sh). CI builds and runs both programs.
cmake_minimum_required(VERSION 3.16)
project(ssmlp_cmake_example C)
find_package(ssmlp 2.0 REQUIRED)
# ssmlp::ssmlp is the shared library where the platform has one; ssmlp::static the archive.
add_executable(soil_impedance_shared ../soil_impedance.c)
target_link_libraries(soil_impedance_shared PRIVATE ssmlp::ssmlp)
add_executable(soil_impedance_static ../soil_impedance.c)
target_link_libraries(soil_impedance_static PRIVATE ssmlp::static)
