// A plug-in built for another ABI: its version does not match, so it must be refused before it registers.
#include "scenario/plugin.h"

extern "C" int xquad_plugin_abi_version() { return xquad::kPluginAbiVersion + 1; }
extern "C" unsigned long long xquad_plugin_layout() { return xquad::kPluginLayout; }
extern "C" void xquad_plugin_register(xquad::PluginRegistrar&) {}
