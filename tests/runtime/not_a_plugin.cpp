// A shared library without the natlm entry points (the "missing symbol" case of the loader tests).
extern "C" int natlm_test_not_a_plugin() { return 42; }
