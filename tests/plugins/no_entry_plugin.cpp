// A shared library that is not an xquad plug-in: it has no entry point.
extern "C" int not_a_plugin() { return 0; }
