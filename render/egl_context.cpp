#include "render/egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES3/gl3.h>

#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>

namespace boomerang::render {

namespace {

struct DisplayState {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLConfig config = nullptr;
  bool surfaceless = false;  // EGL_KHR_surfaceless_context
  std::string platform;      // "EGL device" or "EGL surfaceless (Mesa)"
  std::string error;         // why no display, when display == EGL_NO_DISPLAY
};

std::mutex& InitMutex() {
  static std::mutex m;
  return m;
}
bool g_initialised = false;

bool HasExtension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

std::string EglErrorText(EGLint e) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "EGL error 0x%04x", static_cast<unsigned>(e));
  return buf;
}

// Initialises `display` and picks an ES3 pbuffer-capable config. False on failure.
bool TryDisplay(EGLDisplay display, DisplayState& state, std::string& error) {
  if (display == EGL_NO_DISPLAY) {
    error = "no display";
    return false;
  }
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) {
    error = "eglInitialize: " + EglErrorText(eglGetError());
    return false;
  }
  const EGLint attribs[] = {EGL_RENDERABLE_TYPE,
                            EGL_OPENGL_ES3_BIT,
                            EGL_SURFACE_TYPE,
                            EGL_PBUFFER_BIT,
                            EGL_RED_SIZE,
                            8,
                            EGL_GREEN_SIZE,
                            8,
                            EGL_BLUE_SIZE,
                            8,
                            EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(display, attribs, &config, 1, &count) || count < 1) {
    error = "no OpenGL ES 3 config";
    eglTerminate(display);
    return false;
  }
  state.display = display;
  state.config = config;
  state.surfaceless = HasExtension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context");
  return true;
}

DisplayState InitDisplay() {
  DisplayState state;
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  const char* force_env = std::getenv("BOOMERANG_EGL_PLATFORM");
  const std::string force = force_env ? force_env : "";
  if (!force.empty() && force != "device" && force != "surfaceless") {
    state.error = "BOOMERANG_EGL_PLATFORM must be 'device' or 'surfaceless', not '" + force + "'";
    return state;
  }
  std::string errors;
  if (get_platform_display == nullptr) {
    state.error = "EGL has no eglGetPlatformDisplayEXT (EGL_EXT_platform_base)";
    return state;
  }
  // 1. A hardware device through EGL_EXT_platform_device (skipping Mesa's software device).
  if (force != "surfaceless" && HasExtension(client, "EGL_EXT_platform_device") &&
      HasExtension(client, "EGL_EXT_device_enumeration")) {
    auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    auto query_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
    EGLDeviceEXT devices[16];
    EGLint n = 0;
    if (query_devices && query_devices(16, devices, &n)) {
      for (EGLint i = 0; i < n; ++i) {
        const char* dev_ext = query_string ? query_string(devices[i], EGL_EXTENSIONS) : nullptr;
        if (HasExtension(dev_ext, "EGL_MESA_device_software")) continue;
        std::string error;
        if (TryDisplay(get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr), state, error)) {
          state.platform = "EGL device " + std::to_string(i);
          return state;
        }
        errors += "; device " + std::to_string(i) + ": " + error;
      }
      if (force == "device" && n == 0) errors += "; no EGL devices";
    }
    if (force == "device") {
      state.error = "BOOMERANG_EGL_PLATFORM=device but no hardware EGL device works" + errors;
      return state;
    }
  } else if (force == "device") {
    state.error = "BOOMERANG_EGL_PLATFORM=device but EGL lacks EGL_EXT_platform_device";
    return state;
  }
  // 2. Mesa's surfaceless platform (llvmpipe when there is no GPU).
  if (HasExtension(client, "EGL_MESA_platform_surfaceless")) {
    std::string error;
    if (TryDisplay(get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr), state, error)) {
      state.platform = "EGL surfaceless (Mesa)";
      return state;
    }
    errors += "; surfaceless: " + error;
  } else {
    errors += "; EGL lacks EGL_MESA_platform_surfaceless";
  }
  state.error = "no headless EGL platform gives an OpenGL ES 3 context" + errors;
  return state;
}

DisplayState& Display() {
  static DisplayState state;
  static std::once_flag once;
  std::call_once(once, [] {
    std::lock_guard<std::mutex> lock(InitMutex());
    state = InitDisplay();
    g_initialised = true;
  });
  return state;
}

}  // namespace

bool SetSoftwareRasterizerThreads(int threads) {
  std::lock_guard<std::mutex> lock(InitMutex());
  if (g_initialised || threads < 0) return false;
  setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1);
  return true;
}

bool EglInitialised() {
  std::lock_guard<std::mutex> lock(InitMutex());
  return g_initialised;
}

EglContext::EglContext() {
  DisplayState& d = Display();
  if (d.display == EGL_NO_DISPLAY) throw std::runtime_error("EGL: " + d.error);
  if (!eglBindAPI(EGL_OPENGL_ES_API)) throw std::runtime_error("EGL: eglBindAPI(OpenGL ES) failed");
  const EGLint ctx_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0, EGL_NONE};
  EGLContext ctx = eglCreateContext(d.display, d.config, EGL_NO_CONTEXT, ctx_attribs);
  if (ctx == EGL_NO_CONTEXT) {
    throw std::runtime_error("EGL: eglCreateContext(OpenGL ES 3.0) failed: " + EglErrorText(eglGetError()));
  }
  context_ = ctx;
  if (!d.surfaceless) {
    const EGLint pb_attribs[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
    EGLSurface s = eglCreatePbufferSurface(d.display, d.config, pb_attribs);
    if (s == EGL_NO_SURFACE) {
      eglDestroyContext(d.display, ctx);
      throw std::runtime_error("EGL: eglCreatePbufferSurface failed: " + EglErrorText(eglGetError()));
    }
    surface_ = s;
  }
  MakeCurrent();
  const auto str = [](GLenum e) {
    const GLubyte* s = glGetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  const std::string renderer = str(GL_RENDERER);
  backend_name_ = d.platform + " / " + renderer + " / " + str(GL_VERSION);
  software_ = renderer.find("llvmpipe") != std::string::npos || renderer.find("softpipe") != std::string::npos ||
              renderer.find("swrast") != std::string::npos;
}

EglContext::~EglContext() {
  DisplayState& d = Display();
  if (eglGetCurrentContext() == static_cast<EGLContext>(context_)) {
    eglMakeCurrent(d.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  if (surface_) eglDestroySurface(d.display, static_cast<EGLSurface>(surface_));
  eglDestroyContext(d.display, static_cast<EGLContext>(context_));
}

void EglContext::MakeCurrent() {
  if (eglGetCurrentContext() == static_cast<EGLContext>(context_)) return;
  DisplayState& d = Display();
  eglBindAPI(EGL_OPENGL_ES_API);
  const EGLSurface s = surface_ ? static_cast<EGLSurface>(surface_) : EGL_NO_SURFACE;
  if (!eglMakeCurrent(d.display, s, s, static_cast<EGLContext>(context_))) {
    const EGLint e = eglGetError();
    throw std::runtime_error(
        "EGL: eglMakeCurrent failed (" + EglErrorText(e) + ")" +
        (e == EGL_BAD_ACCESS ? ": the renderer is current on another thread; Release() it there first" : ""));
  }
}

void EglContext::Release() {
  if (eglGetCurrentContext() != static_cast<EGLContext>(context_)) return;
  eglMakeCurrent(Display().display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

}  // namespace boomerang::render
