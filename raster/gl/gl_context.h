// A headless OpenGL 4.5 core context on Mesa's surfaceless EGL platform (no X, no window), and
// the GL entry points folar-gl uses, loaded with eglGetProcAddress.
//
// llvmpipe reads LP_NUM_THREADS when the display is initialised: GlContext sets it first when
// asked, so one process can hold contexts of different thread counts one after the other.
#pragma once

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>

#include <stdexcept>
#include <string>

namespace folar::gl {

// No EGL display or no GL 4.5 core context: the message says which step failed and what to install.
struct GlUnavailable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The list is laid out by hand (clang-format would run the X entries together).
// clang-format off
#define FOLAR_GL_FUNCTIONS(X)                                                                                     \
  X(PFNGLGETSTRINGPROC, glGetString) X(PFNGLGETSTRINGIPROC, glGetStringi) X(PFNGLGETINTEGERVPROC, glGetIntegerv) \
  X(PFNGLGETERRORPROC, glGetError) X(PFNGLCREATESHADERPROC, glCreateShader)                                       \
  X(PFNGLSHADERSOURCEPROC, glShaderSource) X(PFNGLCOMPILESHADERPROC, glCompileShader)                             \
  X(PFNGLGETSHADERIVPROC, glGetShaderiv) X(PFNGLGETSHADERINFOLOGPROC, glGetShaderInfoLog)                         \
  X(PFNGLDELETESHADERPROC, glDeleteShader) X(PFNGLCREATEPROGRAMPROC, glCreateProgram)                             \
  X(PFNGLATTACHSHADERPROC, glAttachShader) X(PFNGLLINKPROGRAMPROC, glLinkProgram)                                 \
  X(PFNGLGETPROGRAMIVPROC, glGetProgramiv) X(PFNGLGETPROGRAMINFOLOGPROC, glGetProgramInfoLog)                     \
  X(PFNGLUSEPROGRAMPROC, glUseProgram) X(PFNGLDELETEPROGRAMPROC, glDeleteProgram)                                 \
  X(PFNGLGETUNIFORMLOCATIONPROC, glGetUniformLocation) X(PFNGLUNIFORM1IPROC, glUniform1i)                         \
  X(PFNGLUNIFORM1FPROC, glUniform1f) X(PFNGLUNIFORM3FPROC, glUniform3f) X(PFNGLUNIFORM1DPROC, glUniform1d)        \
  X(PFNGLUNIFORM3DPROC, glUniform3d) X(PFNGLGENTEXTURESPROC, glGenTextures)                                       \
  X(PFNGLBINDTEXTUREPROC, glBindTexture) X(PFNGLACTIVETEXTUREPROC, glActiveTexture)                               \
  X(PFNGLTEXIMAGE2DPROC, glTexImage2D) X(PFNGLTEXIMAGE3DPROC, glTexImage3D)                                       \
  X(PFNGLTEXPARAMETERIPROC, glTexParameteri) X(PFNGLDELETETEXTURESPROC, glDeleteTextures)                         \
  X(PFNGLGENFRAMEBUFFERSPROC, glGenFramebuffers) X(PFNGLBINDFRAMEBUFFERPROC, glBindFramebuffer)                   \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, glFramebufferTexture2D)                                                        \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, glCheckFramebufferStatus)                                                    \
  X(PFNGLDELETEFRAMEBUFFERSPROC, glDeleteFramebuffers) X(PFNGLVIEWPORTPROC, glViewport)                           \
  X(PFNGLCLEARBUFFERFVPROC, glClearBufferfv) X(PFNGLENABLEPROC, glEnable) X(PFNGLDISABLEPROC, glDisable)          \
  X(PFNGLBLENDFUNCPROC, glBlendFunc) X(PFNGLBLENDEQUATIONPROC, glBlendEquation)                                   \
  X(PFNGLGENVERTEXARRAYSPROC, glGenVertexArrays) X(PFNGLBINDVERTEXARRAYPROC, glBindVertexArray)                   \
  X(PFNGLDELETEVERTEXARRAYSPROC, glDeleteVertexArrays) X(PFNGLGENBUFFERSPROC, glGenBuffers)                       \
  X(PFNGLBINDBUFFERPROC, glBindBuffer) X(PFNGLBUFFERDATAPROC, glBufferData)                                       \
  X(PFNGLBINDBUFFERBASEPROC, glBindBufferBase) X(PFNGLDELETEBUFFERSPROC, glDeleteBuffers)                         \
  X(PFNGLVERTEXATTRIBPOINTERPROC, glVertexAttribPointer)                                                          \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, glEnableVertexAttribArray) X(PFNGLDRAWARRAYSPROC, glDrawArrays)             \
  X(PFNGLREADPIXELSPROC, glReadPixels) X(PFNGLFINISHPROC, glFinish) X(PFNGLPIXELSTOREIPROC, glPixelStorei)        \
  X(PFNGLDISPATCHCOMPUTEPROC, glDispatchCompute) X(PFNGLMEMORYBARRIERPROC, glMemoryBarrier)                       \
  X(PFNGLGETBUFFERSUBDATAPROC, glGetBufferSubData)
// clang-format on

struct Api {
#define FOLAR_GL_DECLARE(type, name) type name = nullptr;
  FOLAR_GL_FUNCTIONS(FOLAR_GL_DECLARE)
#undef FOLAR_GL_DECLARE
};

// The entry points of the current context (valid while a GlContext exists).
const Api& api();

class GlContext {
 public:
  // lpThreads > 0 sets LP_NUM_THREADS before the display is initialised (llvmpipe's rasterizer
  // threads); 0 leaves the environment as it is. Throws GlUnavailable naming the failed step.
  explicit GlContext(int lpThreads = 0);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  std::string renderer() const;  // "llvmpipe (LLVM 15.0.6, 256 bits) | 4.5 (Core Profile) Mesa 22.3.6"
  bool isLlvmpipe() const;

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

// Throws std::runtime_error with the GL error and what was being done, if glGetError reports one.
void checkGl(const char* what);

}  // namespace folar::gl
