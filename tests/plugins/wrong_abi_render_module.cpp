// A render module of another version: the binary refuses it (exit 74) without calling into it.

#include "render/render_module.h"

namespace {
constexpr xquad::RenderModule kOther = {xquad::kRenderModuleAbiVersion + 1, 0, nullptr, nullptr, nullptr};
}  // namespace

extern "C" const xquad::RenderModule* xquad_render_module() { return &kOther; }
