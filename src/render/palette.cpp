// The garment palette: soft, clearly different hues at similar lightness, so panels read apart without
// any one shouting. Every pair is at least 62 sRGB units apart, every entry 65 from the body's warm grey
// and 130 from the seam colour (checked by tests/render).
#include "seamster/render/render_scene.h"

#include <array>

namespace seamster {
namespace {

constexpr std::array<Rgb8, 10> kPanelPalette{{
    {100, 146, 214},  // cornflower
    {232, 128, 106},  // coral
    {124, 188, 120},  // sage
    {240, 198, 80},   // mustard
    {170, 126, 212},  // lavender
    {64, 182, 170},   // teal
    {226, 130, 184},  // rose
    {166, 122, 84},   // camel
    {160, 196, 70},   // chartreuse
    {84, 92, 168},    // indigo
}};

}  // namespace

Rgb8 panelColour(int panel) {
  const int n = static_cast<int>(kPanelPalette.size());
  return kPanelPalette[static_cast<std::size_t>(((panel % n) + n) % n)];
}

int panelPaletteSize() { return static_cast<int>(kPanelPalette.size()); }

}  // namespace seamster
