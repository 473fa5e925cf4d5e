#pragma once
// What an object detector reports for one image: a class label and a 2-D box, as YOLOv7 does
// in the paper's planner (Sec. V-B).

#include <string>

namespace rg {

struct PixelBox {
  int u0 = 0, v0 = 0;  // top-left pixel, inclusive
  int u1 = 0, v1 = 0;  // bottom-right pixel, inclusive
  int width() const { return u1 - u0 + 1; }
  int height() const { return v1 - v0 + 1; }
  bool empty() const { return u1 < u0 || v1 < v0; }
};

struct Detection {
  std::string label;  // object class ("cup", "apple", ...)
  PixelBox box;
  double score = 1.0;  // detector confidence in [0, 1]
  // Ground truth for evaluation only (the planner never reads it): the detected object's root
  // body id in the simulation, -1 for a false positive. A real detector leaves it -1.
  int truth_body = -1;
};

}  // namespace rg
