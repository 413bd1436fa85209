# A user's project on the installed Bullet part: find_package(minnorm COMPONENTS bullet), link minnorm::bullet.
cmake_minimum_required(VERSION 3.20)
project(minnorm_bullet_consumer LANGUAGES CXX)
find_package(minnorm CONFIG REQUIRED COMPONENTS bullet)
if(NOT minnorm_bullet_FOUND)
  message(FATAL_ERROR "find_package(minnorm COMPONENTS bullet) succeeded without setting minnorm_bullet_FOUND")
endif()
add_executable(bullet_consumer main.cpp)
target_link_libraries(bullet_consumer PRIVATE minnorm::bullet)
