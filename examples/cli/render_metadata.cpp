#include "render_metadata.h"

#include "version.h"

namespace folar::cli {

Matrix44f worldToCamera(const View& view) {
  const CameraBasis& c = view.projection.camera;
  const Vec3d r(c.right), u(c.up), b = Vec3d(c.forward) * -1.0, e(c.position);
  // p_cam = (p - e) . (r, u, b): columns r, u, b; the last row is -e . (r, u, b).
  return {float(r.x),        float(u.x),        float(b.x),        0.0f,
          float(r.y),        float(u.y),        float(b.y),        0.0f,
          float(r.z),        float(u.z),        float(b.z),        0.0f,
          float(-dot(e, r)), float(-dot(e, u)), float(-dot(e, b)), 1.0f};
}

Matrix44f worldToNdc(const View& view, double nearPlane) {
  // Camera space to clip space (row vectors): x_clip = (x f - shiftX depth) / aspect,
  // y_clip = y f - shiftY depth, w = depth = -z, z_clip = depth - 2 near (z_ndc = 1 - 2 near / depth).
  const Projection& p = view.projection;
  const double P[4][4] = {{p.focal / p.aspect, 0, 0, 0},
                          {0, p.focal, 0, 0},
                          {p.shiftX / p.aspect, p.shiftY, -1, -1},
                          {0, 0, -2 * nearPlane, 0}};
  const Matrix44f v = worldToCamera(view);
  Matrix44f out{};
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) {
      double sum = 0;
      for (int k = 0; k < 4; ++k) sum += double(v[4 * row + k]) * P[k][col];
      out[4 * row + col] = float(sum);
    }
  return out;
}

Attributes renderAttributes(const RenderInfo& info, bool reproducible) {
  const bool realistic = info.coloring == ColoringMode::Realistic;
  std::string tables;
  for (const std::string& t : info.tables) tables += (tables.empty() ? "" : ", ") + t;
  Attributes a = {{"folar.kind", "render"},
                  {"folar.method", info.method},
                  {"folar.coloring", realistic ? "realistic" : "raw"},
                  {"folar.channels", realistic ? "realistic RGBA (premultiplied)" : "R=tau G=L B=ln L A=1"},
                  {"folar.layout", info.layout},
                  {"folar.scene", info.scenePath},
                  {"folar.sceneJson", info.sceneText},
                  {"folar.tables", tables}};
  if (!info.views.empty()) {
    const double nearPlane = info.nearPlane;
    a.emplace_back("worldToCamera", worldToCamera(info.views[0]));
    a.emplace_back("worldToNDC", worldToNdc(info.views[0], nearPlane));
    if (info.views.size() > 1) {
      a.emplace_back("folar.right.worldToCamera", worldToCamera(info.views[1]));
      a.emplace_back("folar.right.worldToNDC", worldToNdc(info.views[1], nearPlane));
    }
  }
  if (!reproducible) {
    a.emplace_back("folar.version", std::string(kFolarVersion) + " (" + kFolarCommit + ")");
    a.emplace_back("folar.isa", info.isa);
    a.emplace_back("folar.renderMs", info.renderMs);
  }
  return a;
}

}  // namespace folar::cli
