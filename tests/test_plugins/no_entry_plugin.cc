// A shared library that is not a Skate plugin: it has no manifest entry point.
extern "C" __attribute__((visibility("default"))) int skate_test_not_a_plugin() { return 42; }
