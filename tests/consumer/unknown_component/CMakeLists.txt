# Must fail to configure: minnorm has no component "bogus", and find_package must say so.
cmake_minimum_required(VERSION 3.20)
project(minnorm_unknown_component LANGUAGES CXX)
find_package(minnorm CONFIG REQUIRED COMPONENTS bogus)
