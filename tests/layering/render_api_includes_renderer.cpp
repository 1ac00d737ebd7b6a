// Compiled only by the layering test: what links render_api (the command line, the bench) sees the renderer's
// options and module table, not the renderer itself, which lives in the module. This include must fail.
#include "render/renderer.h"
