# A third-party plugin project that knows Skate only through its installed SDK.
cmake_minimum_required(VERSION 3.22)
project(skate_out_of_tree_test LANGUAGES CXX)
find_package(Skate 0.1 REQUIRED)
skate_add_plugin(oot_feet tiny_foot.cc)
