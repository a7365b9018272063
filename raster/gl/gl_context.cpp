#include "gl_context.h"

#include <cstdlib>
#include <sstream>

namespace folar::gl {

namespace {
Api gApi;

std::string eglErrorName(EGLint e) {
  switch (e) {
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    default: {
      std::ostringstream s;
      s << "EGL error 0x" << std::hex << e;
      return s.str();
    }
  }
}

constexpr const char* kInstallHint =
    " (folar-gl needs Mesa's EGL with the surfaceless platform and a GL 4.5 core driver such as llvmpipe: "
    "Debian "
    "packages libegl-mesa0 and libgl1-mesa-dri; a display name in EGL_PLATFORM or a missing "
    "/usr/share/glvnd/egl_vendor.d/50_mesa.json also stops it)";
}  // namespace

const Api& api() { return gApi; }

GlContext::GlContext(int lpThreads) {
  if (lpThreads > 0) setenv("LP_NUM_THREADS", std::to_string(lpThreads).c_str(), 1);
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  const std::string list = clientExtensions ? clientExtensions : "none";
  if (list.find("EGL_MESA_platform_surfaceless") == std::string::npos)
    throw GlUnavailable(
        "no EGL display: the EGL client extension EGL_MESA_platform_surfaceless is missing (client "
        "extensions: " +
        list + ")" + kInstallHint);
  auto getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!getPlatformDisplay)
    throw GlUnavailable(std::string("no EGL display: eglGetPlatformDisplayEXT is missing") + kInstallHint);
  display_ = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display_ == EGL_NO_DISPLAY)
    throw GlUnavailable(
        "no EGL display: eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA) failed with " +
        eglErrorName(eglGetError()) + kInstallHint);
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display_, &major, &minor))
    throw GlUnavailable("no EGL display: eglInitialize on the surfaceless platform failed with " +
                        eglErrorName(eglGetError()) + kInstallHint);
  if (!eglBindAPI(EGL_OPENGL_API))
    throw GlUnavailable("no desktop OpenGL in EGL: eglBindAPI(EGL_OPENGL_API) failed with " +
                        eglErrorName(eglGetError()) + kInstallHint);
  const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                               4,
                               EGL_CONTEXT_MINOR_VERSION,
                               5,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK,
                               EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                               EGL_NONE};
  context_ = eglCreateContext(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
  if (context_ == EGL_NO_CONTEXT)
    throw GlUnavailable(
        "no OpenGL 4.5 core context: eglCreateContext (configless, EGL_KHR_no_config_context) failed with " +
        eglErrorName(eglGetError()) + kInstallHint);
  if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
    throw GlUnavailable(
        "no current OpenGL context: eglMakeCurrent without a surface (EGL_KHR_surfaceless_context) failed "
        "with " +
        eglErrorName(eglGetError()) + kInstallHint);
  std::string missing;
#define FOLAR_GL_LOAD(type, name)                               \
  gApi.name = reinterpret_cast<type>(eglGetProcAddress(#name)); \
  if (!gApi.name) missing += std::string(missing.empty() ? "" : ", ") + #name;
  FOLAR_GL_FUNCTIONS(FOLAR_GL_LOAD)
#undef FOLAR_GL_LOAD
  if (!missing.empty())
    throw GlUnavailable("the OpenGL driver lacks entry points: " + missing + kInstallHint);
}

GlContext::~GlContext() {
  if (display_ != EGL_NO_DISPLAY) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
  gApi = Api{};
}

std::string GlContext::renderer() const {
  const auto* r = reinterpret_cast<const char*>(gApi.glGetString(GL_RENDERER));
  const auto* v = reinterpret_cast<const char*>(gApi.glGetString(GL_VERSION));
  return std::string(r ? r : "?") + " | " + (v ? v : "?");
}

bool GlContext::isLlvmpipe() const { return renderer().find("llvmpipe") != std::string::npos; }

void checkGl(const char* what) {
  const GLenum e = gApi.glGetError();
  if (e != GL_NO_ERROR) {
    std::ostringstream s;
    s << "OpenGL error 0x" << std::hex << e << " while " << what;
    throw std::runtime_error(s.str());
  }
}

}  // namespace folar::gl
