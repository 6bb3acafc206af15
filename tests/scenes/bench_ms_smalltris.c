/* bench_ms_smalltris (benchmark): bench_smalltris's scene drawn into a 4-sample framebuffer object
 * (RGBA8 and depth 24 renderbuffers, GL_MULTISAMPLE on) and resolved into the window by
 * glBlitFramebufferEXT every frame. 1024x768, depth 24. */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#define scene_draw inner_draw
#include "bench_smalltris.c"
#undef scene_draw

static GLuint fbo, rbs[2];
static PFNGLBLITFRAMEBUFFEREXTPROC blit;

void scene_draw(int frame)
{
    if (!fbo) {
        PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC storage =
            (PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC)OSMesaGetProcAddress("glRenderbufferStorageMultisample");
        blit = (PFNGLBLITFRAMEBUFFEREXTPROC)OSMesaGetProcAddress("glBlitFramebufferEXT");
        glGenRenderbuffersEXT(2, rbs);
        glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, rbs[0]);
        storage(GL_RENDERBUFFER_EXT, 4, GL_RGBA8, 1024, 768);
        glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, rbs[1]);
        storage(GL_RENDERBUFFER_EXT, 4, GL_DEPTH_COMPONENT24, 1024, 768);
        glGenFramebuffersEXT(1, &fbo);
        glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fbo);
        glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_RENDERBUFFER_EXT, rbs[0]);
        glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT, rbs[1]);
    }
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fbo);
    glEnable(GL_MULTISAMPLE);
    inner_draw(frame);
    glBindFramebufferEXT(GL_READ_FRAMEBUFFER_EXT, fbo);
    glBindFramebufferEXT(GL_DRAW_FRAMEBUFFER_EXT, 0);
    blit(0, 0, 1024, 768, 0, 0, 1024, 768, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
}
