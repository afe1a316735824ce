// The OpenGL 3.3 core functions the viewer calls, as a table of pointers
// filled at run time from a context's get-proc-address. GL is never linked:
// the same code runs on a GLFW (GLX) context and on OSMesa, which would
// otherwise fight over the gl* symbols.
//
// Include this header instead of <GL/gl.h>. It maps every glXxx name it knows
// to the table, so ordinary GL code (ours and Dear ImGui's OpenGL3 backend,
// compiled with IMGUI_IMPL_OPENGL_LOADER_CUSTOM) calls through the loader.
#ifndef C2G2_VIEWER_GL_GL_FUNCTIONS_H
#define C2G2_VIEWER_GL_GL_FUNCTIONS_H

#if defined(__gl_h_) || defined(__GL_H__)
#error "gl/gl_functions.h must be included before (instead of) <GL/gl.h>"
#endif

#include <GL/glcorearb.h>

#include "gl/gl_proc.h"

// <GL/gl.h> after this header would declare prototypes over our macros:
// mark it as included, and keep GLFW from including it.
#define __gl_h_
#define __GL_H__
#ifndef GLFW_INCLUDE_NONE
#define GLFW_INCLUDE_NONE
#endif

// X(Name, NAME): glName, of type PFNGLNAMEPROC.
#define C2G2_VIEWER_GL_FUNCTION_LIST(X)                            \
  X(ActiveTexture, ACTIVETEXTURE)                                  \
  X(AttachShader, ATTACHSHADER)                                    \
  X(BindBuffer, BINDBUFFER)                                        \
  X(BindFramebuffer, BINDFRAMEBUFFER)                              \
  X(BindRenderbuffer, BINDRENDERBUFFER)                            \
  X(BindSampler, BINDSAMPLER)                                      \
  X(BindTexture, BINDTEXTURE)                                      \
  X(BindVertexArray, BINDVERTEXARRAY)                              \
  X(BlendEquation, BLENDEQUATION)                                  \
  X(BlendEquationSeparate, BLENDEQUATIONSEPARATE)                  \
  X(BlendFunc, BLENDFUNC)                                          \
  X(BlendFuncSeparate, BLENDFUNCSEPARATE)                          \
  X(BufferData, BUFFERDATA)                                        \
  X(BufferSubData, BUFFERSUBDATA)                                  \
  X(CheckFramebufferStatus, CHECKFRAMEBUFFERSTATUS)                \
  X(Clear, CLEAR)                                                  \
  X(ClearColor, CLEARCOLOR)                                        \
  X(ClearDepth, CLEARDEPTH)                                        \
  X(CompileShader, COMPILESHADER)                                  \
  X(CreateProgram, CREATEPROGRAM)                                  \
  X(CreateShader, CREATESHADER)                                    \
  X(CullFace, CULLFACE)                                            \
  X(DeleteBuffers, DELETEBUFFERS)                                  \
  X(DeleteFramebuffers, DELETEFRAMEBUFFERS)                        \
  X(DeleteProgram, DELETEPROGRAM)                                  \
  X(DeleteRenderbuffers, DELETERENDERBUFFERS)                      \
  X(DeleteShader, DELETESHADER)                                    \
  X(DeleteTextures, DELETETEXTURES)                                \
  X(DeleteVertexArrays, DELETEVERTEXARRAYS)                        \
  X(DepthFunc, DEPTHFUNC)                                          \
  X(DepthMask, DEPTHMASK)                                          \
  X(DetachShader, DETACHSHADER)                                    \
  X(Disable, DISABLE)                                              \
  X(DisableVertexAttribArray, DISABLEVERTEXATTRIBARRAY)            \
  X(DrawArrays, DRAWARRAYS)                                        \
  X(DrawElements, DRAWELEMENTS)                                    \
  X(DrawElementsBaseVertex, DRAWELEMENTSBASEVERTEX)                \
  X(Enable, ENABLE)                                                \
  X(EnableVertexAttribArray, ENABLEVERTEXATTRIBARRAY)              \
  X(Finish, FINISH)                                                \
  X(FramebufferRenderbuffer, FRAMEBUFFERRENDERBUFFER)              \
  X(FramebufferTexture2D, FRAMEBUFFERTEXTURE2D)                    \
  X(GenBuffers, GENBUFFERS)                                        \
  X(GenFramebuffers, GENFRAMEBUFFERS)                              \
  X(GenRenderbuffers, GENRENDERBUFFERS)                            \
  X(GenTextures, GENTEXTURES)                                      \
  X(GenVertexArrays, GENVERTEXARRAYS)                              \
  X(GenerateMipmap, GENERATEMIPMAP)                                \
  X(GetAttribLocation, GETATTRIBLOCATION)                          \
  X(GetError, GETERROR)                                            \
  X(GetIntegerv, GETINTEGERV)                                      \
  X(GetProgramInfoLog, GETPROGRAMINFOLOG)                          \
  X(GetProgramiv, GETPROGRAMIV)                                    \
  X(GetShaderInfoLog, GETSHADERINFOLOG)                            \
  X(GetShaderiv, GETSHADERIV)                                      \
  X(GetString, GETSTRING)                                          \
  X(GetStringi, GETSTRINGI)                                        \
  X(GetUniformLocation, GETUNIFORMLOCATION)                        \
  X(IsEnabled, ISENABLED)                                          \
  X(LinkProgram, LINKPROGRAM)                                      \
  X(PixelStorei, PIXELSTOREI)                                      \
  X(PolygonMode, POLYGONMODE)                                      \
  X(ReadBuffer, READBUFFER)                                        \
  X(ReadPixels, READPIXELS)                                        \
  X(RenderbufferStorage, RENDERBUFFERSTORAGE)                      \
  X(Scissor, SCISSOR)                                              \
  X(ShaderSource, SHADERSOURCE)                                    \
  X(TexImage2D, TEXIMAGE2D)                                        \
  X(TexParameteri, TEXPARAMETERI)                                  \
  X(Uniform1f, UNIFORM1F)                                          \
  X(Uniform1i, UNIFORM1I)                                          \
  X(Uniform3fv, UNIFORM3FV)                                        \
  X(Uniform4fv, UNIFORM4FV)                                        \
  X(UniformMatrix4fv, UNIFORMMATRIX4FV)                            \
  X(UseProgram, USEPROGRAM)                                        \
  X(VertexAttribIPointer, VERTEXATTRIBIPOINTER)                    \
  X(VertexAttribPointer, VERTEXATTRIBPOINTER)                      \
  X(Viewport, VIEWPORT)

namespace c2g2::viewer {

struct GlFunctionTable {
#define C2G2_VIEWER_GL_DECLARE_MEMBER(Name, NAME) PFNGL##NAME##PROC Name = nullptr;
  C2G2_VIEWER_GL_FUNCTION_LIST(C2G2_VIEWER_GL_DECLARE_MEMBER)
#undef C2G2_VIEWER_GL_DECLARE_MEMBER
};

// The process's table. One table serves every context: GLX and OSMesa hand
// out context-independent pointers, and the viewer uses one kind per run.
extern GlFunctionTable gl_functions;

// Fills gl_functions with the context's functions (a context must be current
// for GLX). Throws std::runtime_error naming every function get_proc lacks;
// the table is left as it was then.
void load_gl_functions(const GetProc& get_proc);

// Whether load_gl_functions has succeeded in this process.
bool gl_functions_loaded();

}  // namespace c2g2::viewer

// One line per function; keep in the order of the list above.
#define glActiveTexture ::c2g2::viewer::gl_functions.ActiveTexture
#define glAttachShader ::c2g2::viewer::gl_functions.AttachShader
#define glBindBuffer ::c2g2::viewer::gl_functions.BindBuffer
#define glBindFramebuffer ::c2g2::viewer::gl_functions.BindFramebuffer
#define glBindRenderbuffer ::c2g2::viewer::gl_functions.BindRenderbuffer
#define glBindSampler ::c2g2::viewer::gl_functions.BindSampler
#define glBindTexture ::c2g2::viewer::gl_functions.BindTexture
#define glBindVertexArray ::c2g2::viewer::gl_functions.BindVertexArray
#define glBlendEquation ::c2g2::viewer::gl_functions.BlendEquation
#define glBlendEquationSeparate ::c2g2::viewer::gl_functions.BlendEquationSeparate
#define glBlendFunc ::c2g2::viewer::gl_functions.BlendFunc
#define glBlendFuncSeparate ::c2g2::viewer::gl_functions.BlendFuncSeparate
#define glBufferData ::c2g2::viewer::gl_functions.BufferData
#define glBufferSubData ::c2g2::viewer::gl_functions.BufferSubData
#define glCheckFramebufferStatus ::c2g2::viewer::gl_functions.CheckFramebufferStatus
#define glClear ::c2g2::viewer::gl_functions.Clear
#define glClearColor ::c2g2::viewer::gl_functions.ClearColor
#define glClearDepth ::c2g2::viewer::gl_functions.ClearDepth
#define glCompileShader ::c2g2::viewer::gl_functions.CompileShader
#define glCreateProgram ::c2g2::viewer::gl_functions.CreateProgram
#define glCreateShader ::c2g2::viewer::gl_functions.CreateShader
#define glCullFace ::c2g2::viewer::gl_functions.CullFace
#define glDeleteBuffers ::c2g2::viewer::gl_functions.DeleteBuffers
#define glDeleteFramebuffers ::c2g2::viewer::gl_functions.DeleteFramebuffers
#define glDeleteProgram ::c2g2::viewer::gl_functions.DeleteProgram
#define glDeleteRenderbuffers ::c2g2::viewer::gl_functions.DeleteRenderbuffers
#define glDeleteShader ::c2g2::viewer::gl_functions.DeleteShader
#define glDeleteTextures ::c2g2::viewer::gl_functions.DeleteTextures
#define glDeleteVertexArrays ::c2g2::viewer::gl_functions.DeleteVertexArrays
#define glDepthFunc ::c2g2::viewer::gl_functions.DepthFunc
#define glDepthMask ::c2g2::viewer::gl_functions.DepthMask
#define glDetachShader ::c2g2::viewer::gl_functions.DetachShader
#define glDisable ::c2g2::viewer::gl_functions.Disable
#define glDisableVertexAttribArray ::c2g2::viewer::gl_functions.DisableVertexAttribArray
#define glDrawArrays ::c2g2::viewer::gl_functions.DrawArrays
#define glDrawElements ::c2g2::viewer::gl_functions.DrawElements
#define glDrawElementsBaseVertex ::c2g2::viewer::gl_functions.DrawElementsBaseVertex
#define glEnable ::c2g2::viewer::gl_functions.Enable
#define glEnableVertexAttribArray ::c2g2::viewer::gl_functions.EnableVertexAttribArray
#define glFinish ::c2g2::viewer::gl_functions.Finish
#define glFramebufferRenderbuffer ::c2g2::viewer::gl_functions.FramebufferRenderbuffer
#define glFramebufferTexture2D ::c2g2::viewer::gl_functions.FramebufferTexture2D
#define glGenBuffers ::c2g2::viewer::gl_functions.GenBuffers
#define glGenFramebuffers ::c2g2::viewer::gl_functions.GenFramebuffers
#define glGenRenderbuffers ::c2g2::viewer::gl_functions.GenRenderbuffers
#define glGenTextures ::c2g2::viewer::gl_functions.GenTextures
#define glGenVertexArrays ::c2g2::viewer::gl_functions.GenVertexArrays
#define glGenerateMipmap ::c2g2::viewer::gl_functions.GenerateMipmap
#define glGetAttribLocation ::c2g2::viewer::gl_functions.GetAttribLocation
#define glGetError ::c2g2::viewer::gl_functions.GetError
#define glGetIntegerv ::c2g2::viewer::gl_functions.GetIntegerv
#define glGetProgramInfoLog ::c2g2::viewer::gl_functions.GetProgramInfoLog
#define glGetProgramiv ::c2g2::viewer::gl_functions.GetProgramiv
#define glGetShaderInfoLog ::c2g2::viewer::gl_functions.GetShaderInfoLog
#define glGetShaderiv ::c2g2::viewer::gl_functions.GetShaderiv
#define glGetString ::c2g2::viewer::gl_functions.GetString
#define glGetStringi ::c2g2::viewer::gl_functions.GetStringi
#define glGetUniformLocation ::c2g2::viewer::gl_functions.GetUniformLocation
#define glIsEnabled ::c2g2::viewer::gl_functions.IsEnabled
#define glLinkProgram ::c2g2::viewer::gl_functions.LinkProgram
#define glPixelStorei ::c2g2::viewer::gl_functions.PixelStorei
#define glPolygonMode ::c2g2::viewer::gl_functions.PolygonMode
#define glReadBuffer ::c2g2::viewer::gl_functions.ReadBuffer
#define glReadPixels ::c2g2::viewer::gl_functions.ReadPixels
#define glRenderbufferStorage ::c2g2::viewer::gl_functions.RenderbufferStorage
#define glScissor ::c2g2::viewer::gl_functions.Scissor
#define glShaderSource ::c2g2::viewer::gl_functions.ShaderSource
#define glTexImage2D ::c2g2::viewer::gl_functions.TexImage2D
#define glTexParameteri ::c2g2::viewer::gl_functions.TexParameteri
#define glUniform1f ::c2g2::viewer::gl_functions.Uniform1f
#define glUniform1i ::c2g2::viewer::gl_functions.Uniform1i
#define glUniform3fv ::c2g2::viewer::gl_functions.Uniform3fv
#define glUniform4fv ::c2g2::viewer::gl_functions.Uniform4fv
#define glUniformMatrix4fv ::c2g2::viewer::gl_functions.UniformMatrix4fv
#define glUseProgram ::c2g2::viewer::gl_functions.UseProgram
#define glVertexAttribIPointer ::c2g2::viewer::gl_functions.VertexAttribIPointer
#define glVertexAttribPointer ::c2g2::viewer::gl_functions.VertexAttribPointer
#define glViewport ::c2g2::viewer::gl_functions.Viewport

#endif  // C2G2_VIEWER_GL_GL_FUNCTIONS_H
