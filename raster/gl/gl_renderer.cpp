#include "gl_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "errors.h"
#include "folar_gl_shaders.h"
#include "frames.h"
#include "gl_context.h"
#include "icosahedron.h"
#include "lut_axes.h"
#include "lut_sampling.h"
#include "setup.h"

namespace folar::gl {

Filtering parseFiltering(const std::string& name) {
  if (name == "exact") return Filtering::Exact;
  if (name == "hardware") return Filtering::Hardware;
  throw InputError("--filtering: '" + name + "' is not a filtering mode; allowed: exact, hardware");
}
Raster parseRaster(const std::string& name) {
  if (name == "exact") return Raster::Exact;
  if (name == "gl") return Raster::Gl;
  throw InputError("--raster: '" + name + "' is not a raster mode; allowed: exact, gl");
}
const char* filteringName(Filtering f) { return f == Filtering::Exact ? "exact" : "hardware"; }
const char* rasterName(Raster r) { return r == Raster::Exact ? "exact" : "gl"; }

namespace {

using shaders::kShader_background_frag;
using shaders::kShader_folar_common_glsl;
using shaders::kShader_folar_exact_vert;
using shaders::kShader_folar_frag;
using shaders::kShader_folar_gl_vert;
using shaders::kShader_fullscreen_vert;
using shaders::kShader_resolve_frag;
using shaders::kShader_setup_triangle_glsl;
using shaders::kShader_stage_check_comp;
using shaders::kShader_stage_check_frag;
using shaders::kShader_stage_check_glsl;

// The CPU's SetupTriangle as the shader reads it (shaders/setup_triangle.glsl, std430).
struct alignas(32) GpuTriangle {
  double vertex[3][4];
  int64_t x[4], y[4];
  float centreRadius[4];
  int32_t bounds[4];
};
static_assert(sizeof(GpuTriangle) == 192, "GpuTriangle must match the std430 layout of SetupTriangle");

// The two density samples around sigma and the upper one's weight, as lut_sampling.cpp chooses them.
struct DensityRows {
  int slotLo, slotHi, slots;
  float weight;
};
template <class Table>
DensityRows densityRows(const Table& table, double sigma, int slots) {
  const int n = table.resolution();
  const double t = lut::coordOfSigma(sigma);
  const lut::Bracket b = lut::bracket(n, t);
  return {table.slotOf(b.lo), table.slotOf(b.hi), slots,
          static_cast<float>(std::clamp(t, 0.0, 1.0) * (n - 1) - b.lo)};
}

GLuint compile(GLenum kind, const std::string& source, const char* name) {
  const Api& gl = api();
  const GLuint s = gl.glCreateShader(kind);
  const char* text = source.c_str();
  gl.glShaderSource(s, 1, &text, nullptr);
  gl.glCompileShader(s);
  GLint ok = 0;
  gl.glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[8192];
    gl.glGetShaderInfoLog(s, sizeof log, nullptr, log);
    gl.glDeleteShader(s);
    throw std::runtime_error(std::string("GLSL compile error in ") + name + ":\n" + log);
  }
  return s;
}

GLuint link(const std::vector<GLuint>& stages, const char* name) {
  const Api& gl = api();
  const GLuint p = gl.glCreateProgram();
  for (GLuint s : stages) gl.glAttachShader(p, s);
  gl.glLinkProgram(p);
  for (GLuint s : stages) gl.glDeleteShader(s);
  GLint ok = 0;
  gl.glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[8192];
    gl.glGetProgramInfoLog(p, sizeof log, nullptr, log);
    gl.glDeleteProgram(p);
    throw std::runtime_error(std::string("GLSL link error in ") + name + ":\n" + log);
  }
  return p;
}

}  // namespace

struct Renderer::Impl {
  Filtering filtering;
  Raster raster;
  double sigma;
  int raymapN, lsmN, ilsmN;
  DensityRows lsmRows{}, ilsmRows{};
  GLuint texRaymap = 0, texLsm = 0, texIlsm = 0;
  GLuint progFolar = 0, progBackground = 0, progResolve = 0, progStage = 0, progStageFragment = 0;
  GLuint vao = 0, triangleBuffer = 0, vertexBuffer = 0, stageBuffers[3] = {0, 0, 0};
  GLuint fbo[2] = {0, 0}, target[2] = {0, 0};
  int fbWidth = 0, fbHeight = 0;

  GLint loc(GLuint program, const char* name) const { return api().glGetUniformLocation(program, name); }

  std::string header(bool exactRaster) const {
    std::string h = "#version 430 core\n";
    h += filtering == Filtering::Exact ? "#define FOLAR_FILTER_EXACT\n" : "#define FOLAR_FILTER_HARDWARE\n";
    if (exactRaster) h += "#define FOLAR_RASTER_EXACT\n";
    return h;
  }

  void uploadTables(const RaymapTable& raymap, const LsmTable& lsm, const IlsmTable& ilsm) {
    const Api& gl = api();
    const GLint filter = filtering == Filtering::Hardware ? GL_LINEAR : GL_NEAREST;
    auto parameters = [&](GLenum target) {
      gl.glTexParameteri(target, GL_TEXTURE_MIN_FILTER, filter);  // no mipmaps: level 0 only
      gl.glTexParameteri(target, GL_TEXTURE_MAG_FILTER, filter);
      gl.glTexParameteri(target, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      gl.glTexParameteri(target, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      gl.glTexParameteri(target, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
      gl.glTexParameteri(target, GL_TEXTURE_MAX_LEVEL, 0);
    };
    gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    // The twelve ray-mapped textures: one RG32F layer per group (R = tau, G = r), row 0 of the
    // file first, so texel (c, r) is texelFetch(c, r) and t = (r + 0.5) / N.
    const size_t texels = size_t(raymapN) * raymapN;
    std::vector<float> rg(kGroupCount * texels * 2);
    for (int g = 0; g < kGroupCount; ++g)
      for (size_t i = 0; i < texels; ++i) {
        rg[(g * texels + i) * 2] = raymap.channels[2 * g][i];
        rg[(g * texels + i) * 2 + 1] = raymap.channels[2 * g + 1][i];
      }
    gl.glGenTextures(1, &texRaymap);
    gl.glActiveTexture(GL_TEXTURE0);
    gl.glBindTexture(GL_TEXTURE_2D_ARRAY, texRaymap);
    parameters(GL_TEXTURE_2D_ARRAY);
    gl.glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RG32F, raymapN, raymapN, kGroupCount, 0, GL_RG, GL_FLOAT,
                    rg.data());
    // LSM: width N (x), one row per density sample held.
    gl.glGenTextures(1, &texLsm);
    gl.glActiveTexture(GL_TEXTURE1);
    gl.glBindTexture(GL_TEXTURE_2D, texLsm);
    parameters(GL_TEXTURE_2D);
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, lsmN, lsmRows.slots, 0, GL_RED, GL_FLOAT, lsm.total.data());
    // ILSM: N (x) x N (lambda) x density samples held, ln L.
    gl.glGenTextures(1, &texIlsm);
    gl.glActiveTexture(GL_TEXTURE2);
    gl.glBindTexture(GL_TEXTURE_3D, texIlsm);
    parameters(GL_TEXTURE_3D);
    gl.glTexImage3D(GL_TEXTURE_3D, 0, GL_R32F, ilsmN, ilsmN, ilsmRows.slots, 0, GL_RED, GL_FLOAT,
                    ilsm.lnL.data());
    checkGl("uploading the tables");
  }

  void bindTables() const {
    const Api& gl = api();
    gl.glActiveTexture(GL_TEXTURE0);
    gl.glBindTexture(GL_TEXTURE_2D_ARRAY, texRaymap);
    gl.glActiveTexture(GL_TEXTURE1);
    gl.glBindTexture(GL_TEXTURE_2D, texLsm);
    gl.glActiveTexture(GL_TEXTURE2);
    gl.glBindTexture(GL_TEXTURE_3D, texIlsm);
  }

  // The FolarScene uniforms of folar_common.glsl.
  void setSceneUniforms(GLuint p, const Scene& scene) const {
    const Api& gl = api();
    gl.glUniform1f(loc(p, "uSigma"), static_cast<float>(scene.sigma));
    gl.glUniform1f(loc(p, "uFogAlpha"), scene.fog.alpha);
    gl.glUniform1f(loc(p, "uFogS0"), scene.fog.s0);
    gl.glUniform1f(loc(p, "uFogIntensity"), scene.fog.intensity);
    gl.glUniform3f(loc(p, "uFogV0"), scene.fog.v0.x, scene.fog.v0.y, scene.fog.v0.z);
    const LaserFrame& l = scene.laser;
    gl.glUniform3f(loc(p, "uLaserOrigin"), l.origin.x, l.origin.y, l.origin.z);
    gl.glUniform3f(loc(p, "uLaserEx"), l.ex.x, l.ex.y, l.ex.z);
    gl.glUniform3f(loc(p, "uLaserEy"), l.ey.x, l.ey.y, l.ey.z);
    gl.glUniform3f(loc(p, "uLaserEz"), l.ez.x, l.ez.y, l.ez.z);
    gl.glUniform1i(loc(p, "uMidpointExact"), scene.folar.midpoint == MidpointMode::Exact);
    gl.glUniform1i(loc(p, "uAttenuationThesis"), scene.folar.attenuation == AttenuationMode::Thesis);
    gl.glUniform1i(loc(p, "uRaymap"), 0);
    gl.glUniform1i(loc(p, "uLsm"), 1);
    gl.glUniform1i(loc(p, "uIlsm"), 2);
    gl.glUniform1i(loc(p, "uRaymapN"), raymapN);
    gl.glUniform1i(loc(p, "uLsmN"), lsmN);
    gl.glUniform1i(loc(p, "uIlsmN"), ilsmN);
    gl.glUniform1i(loc(p, "uLsmSlotLo"), lsmRows.slotLo);
    gl.glUniform1i(loc(p, "uLsmSlotHi"), lsmRows.slotHi);
    gl.glUniform1i(loc(p, "uLsmSlots"), lsmRows.slots);
    gl.glUniform1f(loc(p, "uLsmWeight"), lsmRows.weight);
    gl.glUniform1i(loc(p, "uIlsmSlotLo"), ilsmRows.slotLo);
    gl.glUniform1i(loc(p, "uIlsmSlotHi"), ilsmRows.slotHi);
    gl.glUniform1i(loc(p, "uIlsmSlots"), ilsmRows.slots);
    gl.glUniform1f(loc(p, "uIlsmWeight"), ilsmRows.weight);
    const RealisticParams& r = scene.realistic;
    gl.glUniform3f(loc(p, "uFogColor"), r.fogColor.x, r.fogColor.y, r.fogColor.z);
    gl.glUniform3f(loc(p, "uLaserColor"), r.laserColor.x, r.laserColor.y, r.laserColor.z);
    gl.glUniform1f(loc(p, "uFogOpacity"), r.fogOpacity);
    gl.glUniform1f(loc(p, "uRealisticA"), r.a);
    gl.glUniform1f(loc(p, "uRealisticB"), r.b);
  }

  void ensureFramebuffers(int w, int h) {
    if (w == fbWidth && h == fbHeight) return;
    const Api& gl = api();
    if (fbo[0]) {
      gl.glDeleteFramebuffers(2, fbo);
      gl.glDeleteTextures(2, target);
    }
    gl.glGenFramebuffers(2, fbo);
    gl.glGenTextures(2, target);
    for (int i = 0; i < 2; ++i) {
      gl.glActiveTexture(GL_TEXTURE3);
      gl.glBindTexture(GL_TEXTURE_2D, target[i]);
      gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
      gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, w, h, 0, GL_RGBA, GL_FLOAT, nullptr);
      gl.glBindFramebuffer(GL_FRAMEBUFFER, fbo[i]);
      gl.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target[i], 0);
      if (gl.glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("the GL_RGBA32F framebuffer of " + std::to_string(w) + "x" +
                                 std::to_string(h) + " is not complete");
    }
    fbWidth = w;
    fbHeight = h;
    checkGl("creating the framebuffers");
  }

  // One view into fbo: returns the framebuffer holding the finished image (0 or 1).
  int drawView(const Scene& scene, const View& view) {
    const Api& gl = api();
    const Projection& proj = view.projection;
    const int w = proj.width, h = proj.height;
    ensureFramebuffers(w, h);
    gl.glBindFramebuffer(GL_FRAMEBUFFER, fbo[0]);
    gl.glViewport(0, 0, w, h);
    const float zero[4] = {0, 0, 0, 0};
    gl.glClearBufferfv(GL_COLOR, 0, zero);
    gl.glBindVertexArray(vao);
    const bool realistic = scene.coloring == ColoringMode::Realistic;
    const CameraBasis& cam = proj.camera;
    // Realistic coloring blends over the background plane's colour where the pixel ray meets it.
    if (realistic && scene.background) {
      gl.glDisable(GL_BLEND);
      gl.glUseProgram(progBackground);
      const GLuint p = progBackground;
      gl.glUniform3d(loc(p, "uEyeD"), cam.position.x, cam.position.y, cam.position.z);
      gl.glUniform3d(loc(p, "uForwardD"), cam.forward.x, cam.forward.y, cam.forward.z);
      gl.glUniform3d(loc(p, "uRightD"), cam.right.x, cam.right.y, cam.right.z);
      gl.glUniform3d(loc(p, "uUpD"), cam.up.x, cam.up.y, cam.up.z);
      const Background& bg = *scene.background;
      gl.glUniform3d(loc(p, "uBgPoint"), bg.point.x, bg.point.y, bg.point.z);
      gl.glUniform3d(loc(p, "uBgNormal"), bg.normal.x, bg.normal.y, bg.normal.z);
      gl.glUniform1d(loc(p, "uFocalD"), proj.focal);
      gl.glUniform1d(loc(p, "uAspectD"), proj.aspect);
      gl.glUniform1d(loc(p, "uShiftXD"), proj.shiftX);
      gl.glUniform1d(loc(p, "uShiftYD"), proj.shiftY);
      gl.glUniform1i(loc(p, "uWidth"), w);
      gl.glUniform1i(loc(p, "uHeight"), h);
      gl.glUniform3f(loc(p, "uBgColor"), bg.color.x, bg.color.y, bg.color.z);
      gl.glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    // The particles back to front and their set-up triangles, from the CPU rasterizer's own set-up
    // stage (setupView: by distance from the point the billboards face, stable for equal distances).
    const ViewGeometry geometry = setupView(scene, view);
    gl.glUseProgram(progFolar);
    const GLuint p = progFolar;
    setSceneUniforms(p, scene);
    gl.glUniform3f(loc(p, "uEye"), cam.position.x, cam.position.y, cam.position.z);
    gl.glUniform1i(loc(p, "uRealistic"), realistic);
    gl.glUniform1i(loc(p, "uHasBackground"), scene.background.has_value());
    gl.glUniform1i(loc(p, "uWidth"), w);
    gl.glUniform1i(loc(p, "uHeight"), h);
    GLsizei vertices = 0;
    if (raster == Raster::Exact) {
      gl.glUniform3d(loc(p, "uEyeD"), cam.position.x, cam.position.y, cam.position.z);
      if (scene.background) {
        gl.glUniform3d(loc(p, "uBgPoint"), scene.background->point.x, scene.background->point.y,
                       scene.background->point.z);
        gl.glUniform3d(loc(p, "uBgNormal"), scene.background->normal.x, scene.background->normal.y,
                       scene.background->normal.z);
      }
      std::vector<GpuTriangle> tris;
      tris.reserve(geometry.triangles.size());
      for (size_t k = 0; k < geometry.triangles.size(); ++k) {
        const SetupTriangle& t = geometry.triangles[k];
        const PreparedParticle& particle = geometry.particles[geometry.triangleParticle[k]];
        GpuTriangle g{};
        for (int i = 0; i < 3; ++i) {
          g.vertex[i][0] = t.v[i].world.x, g.vertex[i][1] = t.v[i].world.y, g.vertex[i][2] = t.v[i].world.z;
          g.vertex[i][3] = t.v[i].w;
          g.x[i] = t.x[i], g.y[i] = t.y[i];
        }
        g.x[3] = t.area;
        g.y[3] = (t.includeZero[0] ? 1 : 0) | (t.includeZero[1] ? 2 : 0) | (t.includeZero[2] ? 4 : 0);
        g.centreRadius[0] = particle.center.x, g.centreRadius[1] = particle.center.y;
        g.centreRadius[2] = particle.center.z, g.centreRadius[3] = particle.radius;
        g.bounds[0] = t.minX, g.bounds[1] = t.maxX, g.bounds[2] = t.minY, g.bounds[3] = t.maxY;
        tris.push_back(g);
      }
      gl.glBindBuffer(GL_SHADER_STORAGE_BUFFER, triangleBuffer);
      gl.glBufferData(GL_SHADER_STORAGE_BUFFER,
                      GLsizeiptr(std::max<size_t>(1, tris.size()) * sizeof(GpuTriangle)),
                      tris.empty() ? nullptr : tris.data(), GL_STREAM_DRAW);
      gl.glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, triangleBuffer);
      vertices = GLsizei(6 * tris.size());
    } else {
      gl.glUniform3f(loc(p, "uCamPosition"), cam.position.x, cam.position.y, cam.position.z);
      gl.glUniform3f(loc(p, "uCamRight"), cam.right.x, cam.right.y, cam.right.z);
      gl.glUniform3f(loc(p, "uCamUp"), cam.up.x, cam.up.y, cam.up.z);
      gl.glUniform3f(loc(p, "uCamForward"), cam.forward.x, cam.forward.y, cam.forward.z);
      gl.glUniform1f(loc(p, "uFocal"), float(proj.focal));
      gl.glUniform1f(loc(p, "uAspect"), float(proj.aspect));
      gl.glUniform1f(loc(p, "uShiftX"), float(proj.shiftX));
      gl.glUniform1f(loc(p, "uShiftY"), float(proj.shiftY));
      gl.glUniform1f(loc(p, "uNear"), float(scene.nearPlane));
      if (scene.background) {
        const Background& bg = *scene.background;
        gl.glUniform3f(loc(p, "uBgPoint"), float(bg.point.x), float(bg.point.y), float(bg.point.z));
        gl.glUniform3f(loc(p, "uBgNormal"), float(bg.normal.x), float(bg.normal.y), float(bg.normal.z));
      }
      // Per vertex: the corner's signs along the quad's right and up axes (billboardQuad's corner
      // order, triangles 0 1 2 and 0 2 3), the particle's centre and radius, and the axes.
      constexpr int kFloats = 12;
      const float sign[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      const int corner[6] = {0, 1, 2, 0, 2, 3};
      std::vector<float> data;
      data.reserve(geometry.particles.size() * 6 * kFloats);
      for (const PreparedParticle& particle : geometry.particles)
        for (int c : corner) {
          const Vec3f& o = particle.center;
          data.insert(data.end(),
                      {sign[c][0], sign[c][1], o.x, o.y, o.z, particle.radius, particle.right.x,
                       particle.right.y, particle.right.z, particle.up.x, particle.up.y, particle.up.z});
        }
      gl.glBindBuffer(GL_ARRAY_BUFFER, vertexBuffer);
      gl.glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(std::max<size_t>(1, data.size()) * sizeof(float)),
                      data.empty() ? nullptr : data.data(), GL_STREAM_DRAW);
      const GLsizei stride = kFloats * sizeof(float);
      gl.glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, nullptr);
      gl.glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(2 * sizeof(float)));
      gl.glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(6 * sizeof(float)));
      gl.glVertexAttribPointer(3, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(9 * sizeof(float)));
      for (GLuint a = 0; a < 4; ++a) gl.glEnableVertexAttribArray(a);
      vertices = GLsizei(data.size() / kFloats);
    }
    // Raw: additive R, G (B, A stay 0 until the resolve); realistic: premultiplied over.
    gl.glEnable(GL_BLEND);
    gl.glBlendEquation(GL_FUNC_ADD);
    if (realistic)
      gl.glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    else
      gl.glBlendFunc(GL_ONE, GL_ONE);
    if (vertices > 0) gl.glDrawArrays(GL_TRIANGLES, 0, vertices);
    gl.glDisable(GL_BLEND);
    int result = 0;
    if (!realistic) {
      gl.glBindFramebuffer(GL_FRAMEBUFFER, fbo[1]);
      gl.glUseProgram(progResolve);
      gl.glActiveTexture(GL_TEXTURE3);
      gl.glBindTexture(GL_TEXTURE_2D, target[0]);
      gl.glUniform1i(loc(progResolve, "uAccumulated"), 3);
      gl.glDrawArrays(GL_TRIANGLES, 0, 3);
      result = 1;
    }
    checkGl("drawing a view");
    return result;
  }

  ImageF readBack(int which, int w, int h) const {
    const Api& gl = api();
    std::vector<float> rgba(size_t(4) * w * h);
    gl.glBindFramebuffer(GL_FRAMEBUFFER, fbo[which]);
    gl.glPixelStorei(GL_PACK_ALIGNMENT, 4);
    gl.glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, rgba.data());
    checkGl("reading the image back");
    ImageF image(w, h, {"R", "G", "B", "A"});
    // GL's row 0 is the bottom row; the project's row 0 is the top.
    for (int y = 0; y < h; ++y) {
      const float* row = &rgba[size_t(4) * w * (h - 1 - y)];
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < 4; ++c) image.at(c, x, y) = row[4 * x + c];
    }
    return image;
  }
};

Renderer::Renderer(const RaymapTable& raymap, const LsmTable& lsm, const IlsmTable& ilsm, double sigma,
                   Filtering filtering, Raster raster)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.filtering = filtering;
  m.raster = raster;
  m.sigma = sigma;
  // The CPU samplers validate the density (range, samples held) with their own messages.
  const LsmSampler lsmCheck(lsm, sigma);
  const IlsmSampler ilsmCheck(ilsm, sigma);
  m.raymapN = raymap.resolution();
  m.lsmN = lsm.resolution();
  m.ilsmN = ilsm.resolution();
  m.lsmRows = densityRows(lsm, sigma, int(lsm.total.size() / size_t(m.lsmN)));
  m.ilsmRows = densityRows(ilsm, sigma, int(ilsm.lnL.size() / (size_t(m.ilsmN) * m.ilsmN)));
  m.uploadTables(raymap, lsm, ilsm);
  const bool exact = raster == Raster::Exact;
  const std::string common = std::string(kShader_folar_common_glsl);
  const std::string triangles = exact ? std::string(kShader_setup_triangle_glsl) : std::string();
  const std::string h = m.header(exact);
  m.progFolar =
      link({compile(GL_VERTEX_SHADER,
                    h + triangles + common + (exact ? kShader_folar_exact_vert : kShader_folar_gl_vert),
                    exact ? "folar_exact.vert" : "folar_gl.vert"),
            compile(GL_FRAGMENT_SHADER, h + triangles + common + kShader_folar_frag, "folar.frag")},
           "the FOLAR program");
  m.progBackground =
      link({compile(GL_VERTEX_SHADER, m.header(false) + kShader_fullscreen_vert, "fullscreen.vert"),
            compile(GL_FRAGMENT_SHADER, m.header(false) + kShader_background_frag, "background.frag")},
           "the background program");
  m.progResolve =
      link({compile(GL_VERTEX_SHADER, m.header(false) + kShader_fullscreen_vert, "fullscreen.vert"),
            compile(GL_FRAGMENT_SHADER, m.header(false) + common + kShader_resolve_frag, "resolve.frag")},
           "the resolve program");
  const std::string stage = m.header(false) + common + kShader_stage_check_glsl;
  m.progStage = link({compile(GL_COMPUTE_SHADER, stage + kShader_stage_check_comp, "stage_check.comp")},
                     "the stage-check program");
  m.progStageFragment =
      link({compile(GL_VERTEX_SHADER, m.header(false) + kShader_fullscreen_vert, "fullscreen.vert"),
            compile(GL_FRAGMENT_SHADER, stage + kShader_stage_check_frag, "stage_check.frag")},
           "the fragment stage-check program");
  const Api& gl = api();
  gl.glGenVertexArrays(1, &m.vao);
  gl.glGenBuffers(1, &m.triangleBuffer);
  gl.glGenBuffers(1, &m.vertexBuffer);
  gl.glGenBuffers(3, m.stageBuffers);
  checkGl("setting up the programs");
}

Renderer::~Renderer() {
  const Api& gl = api();
  if (!gl.glDeleteProgram) return;  // the context is already gone
  Impl& m = *impl_;
  for (GLuint p : {m.progFolar, m.progBackground, m.progResolve, m.progStage, m.progStageFragment})
    gl.glDeleteProgram(p);
  GLuint textures[] = {m.texRaymap, m.texLsm, m.texIlsm};
  gl.glDeleteTextures(3, textures);
  if (m.fbo[0]) {
    gl.glDeleteFramebuffers(2, m.fbo);
    gl.glDeleteTextures(2, m.target);
  }
  GLuint buffers[] = {m.triangleBuffer, m.vertexBuffer, m.stageBuffers[0], m.stageBuffers[1],
                      m.stageBuffers[2]};
  gl.glDeleteBuffers(5, buffers);
  gl.glDeleteVertexArrays(1, &m.vao);
}

Filtering Renderer::filtering() const { return impl_->filtering; }
Raster Renderer::raster() const { return impl_->raster; }

std::vector<ImageF> Renderer::renderViews(const Scene& scene, const std::vector<View>& views) {
  if (scene.sigma != impl_->sigma)
    throw InputError(scene.path + ": the scene's fog density " + std::to_string(scene.sigma) +
                     " is not the one the renderer's tables were set up for");
  if (scene.folar.variant != FolarVariant::Thesis)
    throw InputError(scene.path +
                     ": folar.variant \"plus\" has no GLSL port (docs/porting.md); the port renders the "
                     "thesis variant only");
  // The port has no enclosing form (docs/method.md section 7.10): an eye inside a particle would
  // see part of a billboard through its centre, not the CPU renderer's image.
  for (const View& v : views)
    for (size_t k = 0; k < scene.particles.size(); ++k)
      if (enclosesEye(scene.particles[k], v.projection.camera.position)) {
        const Particle& p = scene.particles[k];
        throw InputError(scene.path + ": /particles/" + std::to_string(k) + " (centre " +
                         describe(Vec3d(p.center)) + ", size " + std::to_string(p.size) +
                         ") contains the eye at " + describe(Vec3d(v.projection.camera.position)) +
                         "; the GLSL port has no form for an eye inside the fog (docs/porting.md): place the "
                         "eye outside every particle (distance to the centre at least size / 2)");
      }
  impl_->bindTables();
  std::vector<ImageF> images;
  for (const View& v : views) {
    const int which = impl_->drawView(scene, v);
    images.push_back(impl_->readBack(which, v.projection.width, v.projection.height));
  }
  return images;
}

ImageF Renderer::render(const Scene& scene) {
  if (scene.stereo) {
    const auto eyes = stereoViews(scene);
    std::vector<ImageF> images = renderViews(scene, {eyes[0], eyes[1]});
    return sideBySide(images[0], images[1]);
  }
  std::vector<ImageF> images = renderViews(scene, {monoView(scene)});
  return std::move(images.front());
}

void Renderer::drawMono(const Scene& scene) {
  impl_->bindTables();
  impl_->drawView(scene, monoView(scene));
  api().glFinish();
}

StageResult Renderer::runStage(Stage stage, const Scene& scene, const std::vector<std::array<float, 4>>& a,
                               const std::vector<std::array<float, 4>>& b, bool inFragmentShader) {
  if (a.size() != b.size()) throw std::invalid_argument("runStage: a and b differ in length");
  const Api& gl = api();
  Impl& m = *impl_;
  m.bindTables();
  const size_t n = a.size();
  const size_t bytes = std::max<size_t>(1, n) * sizeof(float) * 4;
  gl.glBindBuffer(GL_SHADER_STORAGE_BUFFER, m.stageBuffers[0]);
  gl.glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(bytes), n ? a.data() : nullptr, GL_STREAM_DRAW);
  gl.glBindBuffer(GL_SHADER_STORAGE_BUFFER, m.stageBuffers[1]);
  gl.glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(bytes), n ? b.data() : nullptr, GL_STREAM_DRAW);
  for (int i = 0; i < 2; ++i) gl.glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1 + i, m.stageBuffers[i]);
  StageResult r;
  const GLuint p = inFragmentShader ? m.progStageFragment : m.progStage;
  gl.glUseProgram(p);
  m.setSceneUniforms(p, scene);
  gl.glUniform1i(m.loc(p, "uStage"), int(stage));
  gl.glUniform1i(m.loc(p, "uCount"), int(n));
  if (inFragmentShader) {
    const int width = 256, height = int((n + width - 1) / width);
    gl.glUniform1i(m.loc(p, "uStageWidth"), width);
    m.ensureFramebuffers(width, std::max(1, height));
    gl.glBindFramebuffer(GL_FRAMEBUFFER, m.fbo[0]);
    gl.glViewport(0, 0, width, std::max(1, height));
    gl.glDisable(GL_BLEND);
    gl.glBindVertexArray(m.vao);
    gl.glDrawArrays(GL_TRIANGLES, 0, 3);
    std::vector<std::array<float, 4>> pixels(size_t(width) * std::max(1, height));
    gl.glPixelStorei(GL_PACK_ALIGNMENT, 4);
    gl.glReadPixels(0, 0, width, std::max(1, height), GL_RGBA, GL_FLOAT, pixels.data());
    checkGl("running a stage check in a fragment shader");
    r.out.assign(pixels.begin(), pixels.begin() + n);
    return r;
  }
  gl.glBindBuffer(GL_SHADER_STORAGE_BUFFER, m.stageBuffers[2]);
  gl.glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(2 * bytes), nullptr, GL_STREAM_READ);
  gl.glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, m.stageBuffers[2]);
  gl.glDispatchCompute(GLuint((n + 63) / 64), 1, 1);
  gl.glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  std::vector<std::array<float, 4>> both(2 * n);
  gl.glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(2 * n * sizeof(float) * 4), both.data());
  checkGl("running a stage check");
  r.out.assign(both.begin(), both.begin() + n);
  r.aux.assign(both.begin() + n, both.end());
  return r;
}

}  // namespace folar::gl
