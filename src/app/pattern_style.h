// The editor's palette and sizes in one place: soft, distinct panel fills that stay readable under
// black outlines and labels, strong seam colours that pair a seam's two sides, a quiet centimetre grid.
#pragma once

#include <QColor>

namespace seamster::app::style {

inline QColor panelFill(int index) {
  static const QColor fills[] = {QColor(0xcf, 0xe3, 0xf6), QColor(0xf8, 0xd9, 0xc4), QColor(0xd6, 0xee, 0xd2),
                                 QColor(0xea, 0xd9, 0xf2), QColor(0xf9, 0xed, 0xb8), QColor(0xcd, 0xec, 0xea)};
  return fills[index % 6];
}
inline QColor panelOutline(int index) { return panelFill(index).darker(260); }

inline QColor seamColour(int index) {
  static const QColor colours[] = {QColor(0xd6, 0x3b, 0x54), QColor(0x1f, 0x77, 0xb4), QColor(0x2c, 0xa0, 0x2c),
                                   QColor(0x94, 0x52, 0xc4), QColor(0xe0, 0x7b, 0x00), QColor(0x00, 0x8c, 0x8c)};
  return colours[index % 6];
}

inline const QColor kBackground(0xfb, 0xfa, 0xf7);
inline const QColor kGridMinor(0xec, 0xea, 0xe4);
inline const QColor kGridMajor(0xd3, 0xcf, 0xc6);
inline const QColor kGridLabel(0x8d, 0x87, 0x7c);
inline const QColor kText(0x2b, 0x2b, 0x2b);
inline const QColor kSelection(0xff, 0x8c, 0x1a);
inline const QColor kHandle(0x40, 0x40, 0x40);
inline const QColor kPreview(0xd6, 0x3b, 0x54);
inline const QColor kBlock(0x9a, 0xa5, 0xb1);

inline constexpr double kPickRadiusPx = 8.0;
inline constexpr double kHandleRadiusPx = 4.0;

}  // namespace seamster::app::style
