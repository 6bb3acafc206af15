/* tex_spheremap: a sphere textured through GL_SPHERE_MAP coordinate generation (2.11.4) with a
 * bilinear checker texture, perspective, depth test. 128x128. */
#include <GL/gl.h>
#include <math.h>
void scene_config(int *w, int *h, int *d, int *s, int *a){*w=128;*h=128;*d=24;*s=0;*a=0;}
static GLubyte img[64*64*4];
static void sphere(float r, int st, int sl){
  for(int i=0;i<st;i++){ float t0=M_PI*i/st - M_PI/2, t1=M_PI*(i+1)/st - M_PI/2;
    glBegin(GL_QUAD_STRIP);
    for(int j=0;j<=sl;j++){ float p=2*M_PI*j/sl;
      float x0=cosf(t0)*cosf(p), y0=sinf(t0), z0=cosf(t0)*sinf(p);
      float x1=cosf(t1)*cosf(p), y1=sinf(t1), z1=cosf(t1)*sinf(p);
      glNormal3f(x1,y1,z1); glVertex3f(r*x1,r*y1,r*z1); glNormal3f(x0,y0,z0); glVertex3f(r*x0,r*y0,r*z0); }
    glEnd(); } }
void scene_draw(int frame){
    glViewport(0, 0, 128, 128); glDisable(GL_DITHER); glDisable(GL_LIGHTING); glEnable(GL_DEPTH_TEST);
    glClearColor(0.1,0.2,0.3,1); glClear(GL_COLOR_BUFFER_BIT|GL_DEPTH_BUFFER_BIT);
    for(int y=0;y<64;y++) for(int x=0;x<64;x++){ GLubyte *p=img+4*(y*64+x); int c=((x/8)+(y/8))&1; p[0]=c?255:30; p[1]=(GLubyte)(x*4); p[2]=(GLubyte)(y*4); p[3]=255; }
    glTexImage2D(GL_TEXTURE_2D,0,GL_RGBA,64,64,0,GL_RGBA,GL_UNSIGNED_BYTE,img);
    glTexParameteri(GL_TEXTURE_2D,GL_TEXTURE_MIN_FILTER,GL_LINEAR); glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glFrustum(-1,1,-1,1,2,20);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glTranslatef(0,0,-6); glRotatef(30,1,1,0);
    glTexGeni(GL_S,GL_TEXTURE_GEN_MODE,GL_SPHERE_MAP); glTexGeni(GL_T,GL_TEXTURE_GEN_MODE,GL_SPHERE_MAP); glEnable(GL_TEXTURE_GEN_S); glEnable(GL_TEXTURE_GEN_T);
    sphere(1.5, 24, 32);
}
