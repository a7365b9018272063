#include "render_metadata.h"

#include <openssl/evp.h>

#include <algorithm>
#include <memory>
#include <stdexcept>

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
                  {"folar.scene", info.scenePath}};
  if (info.sceneText.size() <= kHeaderSceneBytes)
    a.emplace_back("folar.sceneJson", info.sceneText);
  else
    a.emplace_back("folar.sceneJsonOmitted", "the scene text has " + std::to_string(info.sceneText.size()) +
                                                 " bytes, more than the " +
                                                 std::to_string(kHeaderSceneBytes) + " a header holds");
  a.emplace_back("folar.tables", tables);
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
    a.emplace_back("folar.sceneSha256", sha256Hex(info.sceneText));
    a.emplace_back(kRenderIdKey, info.renderId);
    a.emplace_back("folar.version", std::string(kFolarVersion) + " (" + kFolarCommit + ")");
    a.emplace_back("folar.isa", info.isa);
    a.emplace_back("folar.renderMs", info.renderMs);
  }
  return a;
}

namespace {

// SHA-256 over pieces fed in turn.
class Sha256 {
 public:
  Sha256() : context_(EVP_MD_CTX_new(), EVP_MD_CTX_free) {
    if (!context_ || EVP_DigestInit_ex(context_.get(), EVP_sha256(), nullptr) != 1)
      throw std::runtime_error("SHA-256 is not available");
  }
  void add(const void* data, size_t bytes) { EVP_DigestUpdate(context_.get(), data, bytes); }
  void add(const std::string& text) { add(text.data(), text.size() + 1); }  // with its terminator
  std::string hex(size_t bytes = 32) {
    unsigned char digest[EVP_MAX_MD_SIZE];
    unsigned int length = 0;
    EVP_DigestFinal_ex(context_.get(), digest, &length);
    static const char* digits = "0123456789abcdef";
    std::string out;
    for (size_t i = 0; i < std::min<size_t>(bytes, length); ++i)
      out += digits[digest[i] >> 4], out += digits[digest[i] & 15];
    return out;
  }

 private:
  std::unique_ptr<EVP_MD_CTX, void (*)(EVP_MD_CTX*)> context_;
};

}  // namespace

std::string sha256Hex(const std::string& bytes) {
  Sha256 h;
  h.add(bytes.data(), bytes.size());
  return h.hex();
}

std::string renderId(const RenderInfo& info, const ImageF& image) {
  Sha256 h;
  h.add(std::string("folar render id 1"));
  h.add(info.sceneText);
  h.add(info.method);
  h.add(std::string(info.coloring == ColoringMode::Realistic ? "realistic" : "raw"));
  h.add(std::to_string(info.views.size()) + " views " + std::to_string(image.width) + "x" +
        std::to_string(image.height));
  for (size_t c = 0; c < image.channels.size(); ++c) {
    h.add(image.channelNames[c]);
    h.add(image.channels[c].data(), image.channels[c].size() * sizeof(float));
  }
  return h.hex(16);
}

}  // namespace folar::cli
