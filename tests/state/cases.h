/* The hand-written cases of state_diff.c: every "setter" of setters.tsv, each with values 0
 * and 1. A set function must leave the same state whatever the state before it (it sets
 * every value it touches, not a relative change), since it runs after the other value. */

#define SET(name) static void name(int v)
#define ARG (g_case->arg)

/* ---- rasterization ---- */
SET(s_cull) { glCullFace(v ? GL_FRONT : GL_BACK); }
SET(s_frontface) { glFrontFace(v ? GL_CW : GL_CCW); }
SET(s_hint) { glHint(ARG, v ? GL_NICEST : GL_FASTEST); }
static void u_fogexp2(void) {
    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogf(GL_FOG_DENSITY, 0.8f);
}
SET(s_linewidth) { glLineWidth(v ? 3.0f : 1.0f); }
SET(s_pointsize) { glPointSize(v ? 5.0f : 1.0f); }
SET(s_polymode) { glPolygonMode(GL_FRONT_AND_BACK, v ? GL_LINE : GL_FILL); }
SET(s_polymode_front) {
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPolygonMode(GL_FRONT, v ? GL_POINT : GL_LINE);
}
SET(s_scissor) { v ? glScissor(8, 2, 10, 28) : glScissor(4, 4, 20, 20); }
SET(s_linestipple) { v ? glLineStipple(3, 0x5555) : glLineStipple(1, 0xF0F0); }
static void u_linestipple(void) { glEnable(GL_LINE_STIPPLE); }
SET(s_polystipple) { glPolygonStipple(v ? stipple_b : stipple_a); }
static void u_polystipple(void) { glEnable(GL_POLYGON_STIPPLE); }
SET(s_shade) { glShadeModel(v ? GL_FLAT : GL_SMOOTH); }
SET(s_polyoffset) { v ? glPolygonOffset(2, 8) : glPolygonOffset(0, 0); }
static void u_polyoffset(void) { glEnable(GL_POLYGON_OFFSET_FILL); }
SET(s_viewport) { v ? glViewport(4, 6, 20, 16) : glViewport(0, 0, W, H); }
SET(s_depthrange) { v ? glDepthRange(0.3, 0.6) : glDepthRange(0, 1); }
SET(s_clipplane) {
    GLdouble a[4] = {1, 0, 0, 0}, b[4] = {0.3, 1, 0, 0.2};
    glClipPlane(GL_CLIP_PLANE0, v ? b : a);
}
static void u_clip0(void) { glEnable(GL_CLIP_PLANE0); }
SET(s_pointparam_f) { glPointParameterf(GL_POINT_SIZE_MIN, v ? 6.0f : 0.0f); }
SET(s_pointparam_fv) {
    GLfloat a[3] = {1, 0, 0}, b[3] = {0.2f, 0, 0.5f};
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, v ? b : a);
}
SET(s_pointparam_i) { glPointParameteri(GL_POINT_SIZE_MAX, v ? 2 : 64); }
SET(s_pointparam_iv) {
    GLint a = 0, b = 5;
    glPointParameteriv(GL_POINT_SIZE_MIN, v ? &b : &a);
}
SET(s_pointfade) { glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, v ? 3.0f : 1.0f); }
static void u_pointsize3(void) { glPointSize(3); }

/* ---- per-fragment operations and buffers ---- */
SET(s_clearcolor) { v ? glClearColor(0.9f, 0.2f, 0.1f, 1.0f) : glClearColor(0.1f, 0.15f, 0.2f, 0.3f); }
SET(s_clearstencil) { glClearStencil(v ? 5 : 0); }
SET(s_cleardepth) { glClearDepth(v ? 0.5 : 1.0); }
SET(s_clearaccum) { v ? glClearAccum(0.3f, 0.1f, 0.2f, 0.4f) : glClearAccum(0, 0, 0, 0); }
SET(s_clearindex) { glClearIndex(v ? 5.0f : 0.0f); }
SET(s_indexmask) { glIndexMask(v ? 0x0F : 0xFFFFFFFF); }
SET(s_stencilmask) { glStencilMask(v ? 0x02 : 0xFF); }
SET(s_colormask) { v ? glColorMask(1, 0, 1, 0) : glColorMask(1, 1, 1, 1); }
SET(s_depthmask) { glDepthMask(v ? GL_FALSE : GL_TRUE); }
SET(s_blendfunc) { v ? glBlendFunc(GL_ONE, GL_ONE) : glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA); }
SET(s_blendfuncsep) {
    v ? glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ZERO, GL_ONE)
      : glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO);
}
SET(s_blendcolor) { v ? glBlendColor(0.9f, 0.2f, 0.5f, 0.7f) : glBlendColor(0.1f, 0.6f, 0.3f, 0.2f); }
static void u_blendconst(void) { glBlendFunc(GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_ALPHA); }
SET(s_blendeq) { glBlendEquation(v ? GL_FUNC_REVERSE_SUBTRACT : GL_FUNC_ADD); }
SET(s_blendeq_minmax) { glBlendEquation(v ? GL_MAX : GL_MIN); }
SET(s_logicop) { glLogicOp(v ? GL_XOR : GL_COPY); }
SET(s_logicop2) { glLogicOp(v ? GL_OR_INVERTED : GL_AND); }
static void u_logic(void) { glEnable(GL_COLOR_LOGIC_OP); }
SET(s_stencilfunc) { v ? glStencilFunc(GL_EQUAL, 0, 0xFF) : glStencilFunc(GL_ALWAYS, 1, 0xFF); }
SET(s_stencilop) { v ? glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT) : glStencilOp(GL_KEEP, GL_KEEP, GL_INCR); }
SET(s_depthfunc) { glDepthFunc(v ? GL_GREATER : GL_LESS); }
SET(s_depthfunc2) { glDepthFunc(v ? GL_ALWAYS : GL_LEQUAL); }
SET(s_alphafunc) { v ? glAlphaFunc(GL_LESS, 0.7f) : glAlphaFunc(GL_GREATER, 0.7f); }
static void u_alpha(void) { glEnable(GL_ALPHA_TEST); }
SET(s_drawbuffer) { glDrawBuffer(v ? GL_NONE : GL_FRONT); }
SET(s_readbuffer) { glReadBuffer(v ? GL_FRONT_LEFT : GL_FRONT); }
SET(s_samplecoverage) { v ? glSampleCoverage(0.5f, GL_TRUE) : glSampleCoverage(1.0f, GL_FALSE); }
SET(s_listbase) { glListBase(v ? 2 : 0); }

/* ---- lighting ---- */
SET(s_colormaterial) {
    /* Absolute: with GL_COLOR_MATERIAL on, the previous mode's parameters keep the color. */
    GLfloat amb[4] = {0.2f, 0.2f, 0.2f, 1}, dif[4] = {0.8f, 0.8f, 0.8f, 1}, emi[4] = {0, 0, 0, 1};
    glDisable(GL_COLOR_MATERIAL);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, amb);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, dif);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, emi);
    glColorMaterial(GL_FRONT_AND_BACK, v ? GL_EMISSION : GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
}
SET(s_light_pos) {
    GLfloat a[4] = {0.3f, 0.4f, 1, 0}, b[4] = {-0.6f, 0.2f, 0.8f, 0};
    glLightfv(GL_LIGHT0, GL_POSITION, v ? b : a);
}
SET(s_light_dif) {
    GLfloat a[4] = {0.8f, 0.8f, 0.8f, 1}, b[4] = {0.2f, 0.9f, 0.3f, 1};
    glLightfv(GL_LIGHT0, GL_DIFFUSE, v ? b : a);
}
SET(s_light_cutoff) { glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, v ? 20.0f : 180.0f); }
static void u_spot(void) {
    GLfloat p[4] = {0.1f, 0, 0.5f, 1}, d[3] = {0, 0, -1};
    glLightfv(GL_LIGHT0, GL_POSITION, p);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, d);
}
SET(s_light_exp) { glLighti(GL_LIGHT0, GL_SPOT_EXPONENT, v ? 40 : 0); }
static void u_spot60(void) {
    u_spot();
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 60);
}
SET(s_light_amb_iv) {
    GLint a[4] = {0, 0, 0, 2147483647}, b[4] = {2147483647, 0, 1073741823, 2147483647};
    glLightiv(GL_LIGHT0, GL_AMBIENT, v ? b : a);
}
SET(s_light_atten) { glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, v ? 3.0f : 1.0f); }
SET(s_lm_cc_i) { glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, v ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR); }
SET(s_lm_cc_f) {
    glLightModelf(GL_LIGHT_MODEL_COLOR_CONTROL, (GLfloat)(v ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR));
}
SET(s_lm_cc_fv) {
    GLfloat m = (GLfloat)(v ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
    glLightModelfv(GL_LIGHT_MODEL_COLOR_CONTROL, &m);
}
SET(s_lm_cc_iv) {
    GLint m = v ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR;
    glLightModeliv(GL_LIGHT_MODEL_COLOR_CONTROL, &m);
}
static void u_texmod(void) { glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE); }
SET(s_lm_local) { glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, v ? 1.0f : 0.0f); }
SET(s_lm_amb) {
    GLfloat a[4] = {0.2f, 0.2f, 0.2f, 1}, b[4] = {0.6f, 0.1f, 0.1f, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v ? b : a);
}
SET(s_lm_twoside) {
    GLint t = v;
    glLightModeliv(GL_LIGHT_MODEL_TWO_SIDE, &t);
}
SET(s_lm_twoside_i) { glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, v); }
SET(s_mat_shin_f) { glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, v ? 60.0f : 5.0f); }
SET(s_mat_dif_fv) {
    GLfloat a[4] = {0.8f, 0.8f, 0.8f, 1}, b[4] = {0.9f, 0.5f, 0.1f, 0.6f};
    glMaterialfv(GL_FRONT, GL_DIFFUSE, v ? b : a);
}
SET(s_mat_shin_i) { glMateriali(GL_FRONT_AND_BACK, GL_SHININESS, v ? 100 : 2); }
SET(s_mat_emi_iv) {
    GLint a[4] = {0, 0, 0, 2147483647}, b[4] = {0, 1073741823, 536870911, 2147483647};
    glMaterialiv(GL_FRONT_AND_BACK, GL_EMISSION, v ? b : a);
}

/* ---- fog ---- */
SET(s_fog_mode) { glFogi(GL_FOG_MODE, v ? GL_EXP2 : GL_LINEAR); }
SET(s_fog_density) { glFogf(GL_FOG_DENSITY, v ? 1.2f : 0.3f); }
static void u_fogexp(void) { glFogi(GL_FOG_MODE, GL_EXP); }
SET(s_fog_color) {
    GLfloat a[4] = {0.3f, 0.5f, 0.7f, 1}, b[4] = {0.9f, 0.8f, 0.1f, 0.5f};
    glFogfv(GL_FOG_COLOR, v ? b : a);
}
SET(s_fog_src) {
    GLint m = v ? GL_FOG_COORD : GL_FRAGMENT_DEPTH;
    glFogiv(GL_FOG_COORD_SRC, &m);
}
SET(s_fog_start) { glFogf(GL_FOG_START, v ? 1.8f : 0.8f); }
SET(s_fog_end_i) { glFogi(GL_FOG_END, v ? 2 : 4); }

/* ---- texturing ---- */
SET(s_tp_mag) { glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, v ? GL_LINEAR : GL_NEAREST); }
SET(s_tp_wrap) { glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLfloat)(v ? GL_REPEAT : GL_CLAMP_TO_EDGE)); }
SET(s_tp_border) {
    GLfloat a[4] = {0, 0, 0, 0}, b[4] = {0.9f, 0.1f, 0.6f, 1};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, v ? b : a);
}
static void u_clampborder(void) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
}
SET(s_tp_min) {
    GLint m = v ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST;
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &m);
}
SET(s_tp_maxlevel) { glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, v ? 1.0f : 1000.0f); }
SET(s_tp_baselevel) { glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, v ? 1 : 0); }
SET(s_tp_minlod) { glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, v ? 2.5f : -1000.0f); }
static void u_mipnearest(void) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
}
SET(s_tp_wrap_t) { glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, v ? GL_MIRRORED_REPEAT : GL_CLAMP_TO_EDGE); }
SET(s_teximage1d) { glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, pattern(8, 1, v)); }
SET(s_teximage2d) { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, pattern(8, 8, v)); }
SET(s_teximage2d_size) {
    if (v)
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, pattern(4, 4, 1));
    else
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex8);
}
SET(s_teximage3d) {
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, pattern(4, 8, v));
}
SET(s_texsub1d) {
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex1d);
    glTexSubImage1D(GL_TEXTURE_1D, 0, 2, 4, GL_RGBA, GL_UNSIGNED_BYTE, pattern(4, 1, v));
}
SET(s_texsub2d) {
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex8);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 1, 4, 5, GL_RGBA, GL_UNSIGNED_BYTE, pattern(4, 5, v));
}
SET(s_texsub3d) {
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex3d);
    glTexSubImage3D(GL_TEXTURE_3D, 0, 1, 0, 0, 3, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, pattern(3, 8, v));
}
/* Fill the framebuffer's 8x8 at (24, 24) with a color of value v, for the copies; leaves the
 * clear color and scissor state as init() set them. */
static void copy_source(int v) {
    glScissor(24, 24, 8, 8);
    glEnable(GL_SCISSOR_TEST);
    v ? glClearColor(0.1f, 0.8f, 0.3f, 1) : glClearColor(0.9f, 0.2f, 0.1f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glScissor(0, 0, W, H);
    glClearColor(0.1f, 0.15f, 0.2f, 0.3f);
}
SET(s_copytex1d) {
    copy_source(v);
    glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 24, 26, 8, 0);
}
SET(s_copytex2d) {
    copy_source(v);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 24, 24, 8, 8, 0);
}
SET(s_copytexsub1d) {
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex1d);
    copy_source(v);
    glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 3, 24, 27, 4);
}
SET(s_copytexsub2d) {
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex8);
    copy_source(v);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 2, 2, 24, 24, 4, 4);
}
SET(s_copytexsub3d) {
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex3d);
    copy_source(v);
    glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 1, 1, 0, 24, 24, 3, 3);
}
SET(s_bindtex) { glBindTexture(GL_TEXTURE_2D, v ? 5 : 1); }
SET(s_bindtex_cube) { glBindTexture(GL_TEXTURE_CUBE_MAP, v ? 0 : 4); }
static void u_cube(void) { glEnable(GL_TEXTURE_CUBE_MAP); }
SET(s_deletetex) {
    GLuint t = 6;
    glBindTexture(GL_TEXTURE_2D, 6);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, pattern(8, 8, 0));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    if (v) glDeleteTextures(1, &t); /* the binding falls back to texture 0 */
}
SET(s_prioritize) {
    GLuint t = 1;
    GLclampf p = v ? 0.25f : 1.0f;
    glPrioritizeTextures(1, &t, &p);
}
SET(s_activetex) { glActiveTexture(v ? GL_TEXTURE1 : GL_TEXTURE0); }
SET(s_activetex_env) {
    /* The selector decides which unit's environment a following glTexEnv sets. */
    glActiveTexture(GL_TEXTURE1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glActiveTexture(GL_TEXTURE0);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glActiveTexture(v ? GL_TEXTURE1 : GL_TEXTURE0);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
}
SET(s_texenv_i) { glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, v ? GL_DECAL : GL_MODULATE); }
SET(s_texenv_f) { glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLfloat)(v ? GL_ADD : GL_REPLACE)); }
SET(s_texenv_color) {
    GLfloat a[4] = {0, 0, 0, 0}, b[4] = {0.2f, 0.9f, 0.4f, 0.6f};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, v ? b : a);
}
static void u_envblend(void) { glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND); }
SET(s_texenv_combine) {
    GLint m = v ? GL_ADD_SIGNED : GL_MODULATE;
    glTexEnviv(GL_TEXTURE_ENV, GL_COMBINE_RGB, &m);
}
static void u_envcombine(void) { glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE); }
SET(s_texenv_lodbias) { glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, v ? 2.0f : 0.0f); }
static void u_texgen(void) {
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glRotatef(30, 0, 0, 1); /* eye and object coordinates differ */
}
SET(s_texgen_i) { glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, v ? GL_EYE_LINEAR : GL_OBJECT_LINEAR); }
SET(s_texgen_f) { glTexGenf(GL_T, GL_TEXTURE_GEN_MODE, (GLfloat)(v ? GL_SPHERE_MAP : GL_OBJECT_LINEAR)); }
SET(s_texgen_d) { glTexGend(GL_S, GL_TEXTURE_GEN_MODE, (GLdouble)(v ? GL_SPHERE_MAP : GL_EYE_LINEAR)); }
SET(s_texgen_dv) {
    GLdouble a[4] = {1, 0, 0, 0}, b[4] = {0.5, 0.5, 0, 0.2};
    glTexGendv(GL_S, GL_OBJECT_PLANE, v ? b : a);
}
SET(s_texgen_fv) {
    GLfloat a[4] = {0, 1, 0, 0}, b[4] = {0.3f, -0.6f, 0, 0.5f};
    glTexGenfv(GL_T, GL_EYE_PLANE, v ? b : a);
}
static void u_texgen_eye_t(void) {
    u_texgen();
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
}
SET(s_texgen_iv) {
    GLint a[4] = {1, 0, 0, 0}, b[4] = {0, 1, 0, 1};
    glTexGeniv(GL_S, GL_OBJECT_PLANE, v ? b : a);
}

/* ---- evaluators ---- */
SET(s_map1f) {
    GLfloat a[3][3] = {{-0.9f, -0.7f, 0}, {0, 0.9f, 0.3f}, {0.9f, -0.5f, -0.2f}};
    GLfloat b[2][3] = {{-0.8f, 0.6f, 0.2f}, {0.7f, -0.9f, 0}};
    v ? glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, &b[0][0]) : glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 3, &a[0][0]);
}
SET(s_map1d) {
    GLdouble a[2][4] = {{1, 0, 0, 1}, {0, 0, 1, 1}}, b[3][4] = {{0, 1, 0, 1}, {1, 1, 0, 1}, {0, 1, 1, 0.5}};
    v ? glMap1d(GL_MAP1_COLOR_4, 0, 1, 4, 3, &b[0][0]) : glMap1d(GL_MAP1_COLOR_4, 0, 1, 4, 2, &a[0][0]);
}
static void u_map1color(void) { glEnable(GL_MAP1_COLOR_4); }
SET(s_map2f) {
    GLfloat a[2][2][3] = {{{-0.7f, -0.7f, 0.4f}, {0.7f, -0.6f, -0.3f}}, {{-0.6f, 0.7f, -0.4f}, {0.8f, 0.8f, 0.5f}}};
    GLfloat b[2][2][3] = {{{-0.9f, -0.2f, 0}, {0.2f, -0.9f, 0}}, {{-0.3f, 0.9f, 0}, {0.9f, 0.4f, 0}}};
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, v ? &b[0][0][0] : &a[0][0][0]);
}
SET(s_map2d) {
    GLdouble a[2][2][4] = {{{1, 0, 0, 1}, {0, 1, 0, 1}}, {{0, 0, 1, 1}, {1, 1, 1, 0.5}}};
    GLdouble b[2][2][4] = {{{0, 1, 1, 1}, {1, 0, 1, 1}}, {{1, 1, 0, 1}, {0.2, 0.2, 0.2, 1}}};
    glMap2d(GL_MAP2_COLOR_4, 0, 1, 4, 2, 0, 1, 8, 2, v ? &b[0][0][0] : &a[0][0][0]);
}
static void u_map2color(void) { glEnable(GL_MAP2_COLOR_4); }
SET(s_mapgrid1f) { v ? glMapGrid1f(6, 0.2f, 0.7f) : glMapGrid1f(6, 0, 1); }
SET(s_mapgrid1d) { v ? glMapGrid1d(2, 0.0, 1.0) : glMapGrid1d(6, 0.0, 1.0); }
SET(s_mapgrid2f) { v ? glMapGrid2f(4, 0.1f, 0.6f, 4, 0.3f, 1) : glMapGrid2f(4, 0, 1, 4, 0, 1); }
SET(s_mapgrid2d) { v ? glMapGrid2d(2, 0, 1, 3, 0, 1) : glMapGrid2d(4, 0, 1, 4, 0, 1); }

/* ---- pixels ---- */
SET(s_pixelzoom) { v ? glPixelZoom(2, 1.5f) : glPixelZoom(1, 1); }
SET(s_pt_redscale) { glPixelTransferf(GL_RED_SCALE, v ? 0.4f : 1.0f); }
SET(s_pt_greenbias) { glPixelTransferf(GL_GREEN_BIAS, v ? 0.3f : 0.0f); }
SET(s_pt_mapcolor) { glPixelTransferi(GL_MAP_COLOR, v); }
static void u_maps(void) {
    GLfloat r[2] = {0.9f, 0.1f};
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, r);
}
static void u_mapcolor(void) {
    glPixelTransferi(GL_MAP_COLOR, 1);
    GLfloat one[2] = {0, 1};
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, one);
    glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 2, one);
    glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 2, one);
    glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 2, one);
}
SET(s_pixelmap_fv) {
    GLfloat a[2] = {0, 1}, b[3] = {1, 0.2f, 0.6f};
    v ? glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 3, b) : glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, a);
}
SET(s_pixelmap_uiv) {
    GLuint a[2] = {0, 0xFFFFFFFFu}, b[2] = {0xFFFFFFFFu, 0x40000000u};
    glPixelMapuiv(GL_PIXEL_MAP_G_TO_G, 2, v ? b : a);
}
SET(s_pixelmap_usv) {
    GLushort a[2] = {0, 0xFFFF}, b[4] = {0x8000, 0xFFFF, 0, 0x2000};
    v ? glPixelMapusv(GL_PIXEL_MAP_B_TO_B, 4, b) : glPixelMapusv(GL_PIXEL_MAP_B_TO_B, 2, a);
}
SET(s_ps_rowlength) { glPixelStorei(GL_UNPACK_ROW_LENGTH, v ? 8 : 0); }
SET(s_ps_skippixels) { glPixelStoref(GL_UNPACK_SKIP_PIXELS, v ? 2.0f : 0.0f); }
SET(s_ps_unpackalign) { glPixelStorei(GL_UNPACK_ALIGNMENT, v ? 4 : 1); }
SET(s_ps_lsbfirst) { glPixelStorei(GL_UNPACK_LSB_FIRST, v); }
SET(s_ps_packalign) { glPixelStorei(GL_PACK_ALIGNMENT, v ? 1 : 4); }
SET(s_ps_packrow) { glPixelStoref(GL_PACK_ROW_LENGTH, v ? 7.0f : 0.0f); }

/* ---- matrices (not attribute state) ---- */
static void mv_base(void) {
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    base_modelview();
}
SET(s_matrixmode) {
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    mv_base();
    glMatrixMode(v ? GL_TEXTURE : GL_MODELVIEW);
    glTranslatef(0.25f, 0.1f, 0);
}
SET(s_loadidentity) {
    static const GLfloat m[16] = {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1, 0, -0.5f, -0.5f, 0, 1};
    glMatrixMode(GL_TEXTURE);
    glLoadMatrixf(m);
    if (v) glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
}
SET(s_loadmatrixf) {
    GLfloat m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, v ? 0.3f : -0.1f, 0, -2, 1};
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(m);
}
SET(s_loadmatrixd) {
    GLdouble m[16] = {1, 0, 0, 0, v ? 0.4 : 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -2, 1};
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(m);
}
SET(s_multmatrixf) {
    GLfloat m[16] = {v ? 0.6f : 1.1f, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    mv_base();
    glMultMatrixf(m);
}
SET(s_multmatrixd) {
    GLdouble m[16] = {1, 0, 0, 0, 0, v ? 0.5 : 0.9, 0, 0, 0, 0, 1, 0, 0, v ? 0.2 : 0, 0, 1};
    mv_base();
    glMultMatrixd(m);
}
SET(s_rotatef) {
    mv_base();
    glRotatef(v ? -35.0f : 10.0f, 0, 0, 1);
}
SET(s_rotated) {
    mv_base();
    glRotated(v ? 40.0 : 5.0, 1, 1, 0);
}
SET(s_scalef) {
    mv_base();
    v ? glScalef(0.5f, 0.8f, 1) : glScalef(1.2f, 1, 1);
}
SET(s_scaled) {
    mv_base();
    v ? glScaled(0.7, 0.7, 0.7) : glScaled(1, 1.3, 1);
}
SET(s_translatef) {
    mv_base();
    glTranslatef(v ? 0.3f : -0.2f, 0.1f, 0);
}
SET(s_translated) {
    mv_base();
    glTranslated(0, v ? -0.25 : 0.15, v ? 0.5 : 0);
}
SET(s_frustum) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    v ? glFrustum(-0.3, 0.6, -0.4, 0.4, 0.8, 5) : glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 4.5);
    glMatrixMode(GL_MODELVIEW);
}
SET(s_ortho) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    v ? glOrtho(-1.2, 0.8, -0.9, 1.1, 0.5, 4.5) : glOrtho(-1, 1, -1, 1, 0.5, 4.5);
    glMatrixMode(GL_MODELVIEW);
}
SET(s_loadtransposef) {
    GLfloat m[16] = {1, 0, 0, v ? 0.3f : 0.0f, 0, 1, 0, 0.1f, 0, 0, 1, -2, 0, 0, 0, 1};
    glMatrixMode(GL_MODELVIEW);
    glLoadTransposeMatrixf(m);
}
SET(s_loadtransposed) {
    GLdouble m[16] = {1, v ? 0.5 : 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, -2, 0, 0, 0, 1};
    glMatrixMode(GL_MODELVIEW);
    glLoadTransposeMatrixd(m);
}
SET(s_multtransposef) {
    GLfloat m[16] = {1, 0, 0, v ? -0.3f : 0.2f, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    mv_base();
    glMultTransposeMatrixf(m);
}
SET(s_multtransposed) {
    GLdouble m[16] = {v ? 0.8 : 1, 0, 0, 0, 0, 1, 0, v ? 0.2 : 0, 0, 0, 1, 0, 0, 0, 0, 1};
    mv_base();
    glMultTransposeMatrixd(m);
}

/* ---- vertex arrays and buffer objects ---- */
SET(s_vertexptr) { v ? glVertexPointer(2, GL_FLOAT, 12, arr_v) : glVertexPointer(3, GL_FLOAT, 0, arr_v); }
SET(s_colorptr) { v ? glColorPointer(3, GL_UNSIGNED_BYTE, 0, arr_cub) : glColorPointer(4, GL_FLOAT, 0, arr_c); }
SET(s_normalptr) { glNormalPointer(GL_FLOAT, 0, v ? arr_n2 : arr_n); }
static void u_normalarr(void) { glEnableClientState(GL_NORMAL_ARRAY); }
SET(s_texcoordptr) { glTexCoordPointer(2, GL_FLOAT, 0, v ? arr_t2 : arr_t); }
static void u_texarr(void) { glEnableClientState(GL_TEXTURE_COORD_ARRAY); }
SET(s_edgeptr) { glEdgeFlagPointer(0, v ? arr_e2 : arr_e); }
static void u_edgearr(void) { glEnableClientState(GL_EDGE_FLAG_ARRAY); }
SET(s_indexptr) { v ? glIndexPointer(GL_FLOAT, 4, arr_idx_f) : glIndexPointer(GL_SHORT, 0, arr_idx_s); }
SET(s_fogptr) { glFogCoordPointer(GL_FLOAT, 0, v ? arr_f2 : arr_f); }
static void u_fogarr(void) { glEnableClientState(GL_FOG_COORD_ARRAY); }
SET(s_secondaryptr) { glSecondaryColorPointer(3, GL_FLOAT, 0, v ? arr_s2 : arr_s); }
static void u_secarr(void) { glEnableClientState(GL_SECONDARY_COLOR_ARRAY); }
SET(s_interleaved) { v ? glInterleavedArrays(GL_C3F_V3F, 0, arr_c3v3) : glInterleavedArrays(GL_V3F, 0, arr_v); }
SET(s_clientstate) { v ? glEnableClientState(GL_COLOR_ARRAY) : glDisableClientState(GL_COLOR_ARRAY); }
SET(s_clientstate_normal) { v ? glDisableClientState(GL_NORMAL_ARRAY) : glEnableClientState(GL_NORMAL_ARRAY); }
static void u_vertexarr(void) { glEnableClientState(GL_VERTEX_ARRAY); }
SET(s_clientactive) {
    glClientActiveTexture(GL_TEXTURE1);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE0);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(v ? GL_TEXTURE1 : GL_TEXTURE0);
    glTexCoordPointer(2, GL_FLOAT, 0, arr_t2);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
}
SET(s_bindbuffer_elements) { glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, v ? 3 : 2); }
SET(s_bindbuffer_array) {
    glBindBuffer(GL_ARRAY_BUFFER, v ? 4 : 1);
    glVertexPointer(3, GL_FLOAT, 0, (const void *)0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}
static void u_vbo1(void) {
    glBindBuffer(GL_ARRAY_BUFFER, 1);
    glVertexPointer(3, GL_FLOAT, 0, (const void *)0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}
SET(s_bufferdata) {
    glBindBuffer(GL_ARRAY_BUFFER, 1);
    glBufferData(GL_ARRAY_BUFFER, sizeof arr_v, v ? (const void *)arr_v2 : (const void *)arr_v, GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}
SET(s_buffersubdata) {
    glBindBuffer(GL_ARRAY_BUFFER, 1);
    glBufferData(GL_ARRAY_BUFFER, sizeof arr_v, arr_v, GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 12, 36, v ? (const void *)arr_v2 : (const void *)&arr_v[1][0]);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}
SET(s_mapbuffer) {
    glBindBuffer(GL_ARRAY_BUFFER, 1);
    void *p = glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    if (p) memcpy(p, v ? (const void *)arr_v2 : (const void *)arr_v, sizeof arr_v);
    glUnmapBuffer(GL_ARRAY_BUFFER);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}
SET(s_deletebuffer) {
    GLuint b = 9;
    glBindBuffer(GL_ARRAY_BUFFER, 9);
    glBufferData(GL_ARRAY_BUFFER, 16, NULL, GL_STATIC_DRAW);
    if (v) glDeleteBuffers(1, &b); /* the binding falls back to 0 */
}

static const Case CASES[] = {
    /* rasterization */
    {"glCullFace", "GL_BACK / GL_FRONT", U_CULL | U_LIT, s_cull},
    {"glFrontFace", "GL_CCW / GL_CW", U_CULL, s_frontface},
    {"glHint", "GL_FOG_HINT (EXP2: per-vertex fog differs)", U_FOG, s_hint, NULL, u_fogexp2, GL_FOG_HINT},
    {"glHint", "GL_PERSPECTIVE_CORRECTION_HINT", PROBE | U_TEX, s_hint, probe_get, NULL,
     GL_PERSPECTIVE_CORRECTION_HINT, GL_PERSPECTIVE_CORRECTION_HINT},
    {"glHint", "GL_LINE_SMOOTH_HINT", PROBE, s_hint, probe_get, NULL, GL_LINE_SMOOTH_HINT, GL_LINE_SMOOTH_HINT},
    {"glHint", "GL_GENERATE_MIPMAP_HINT", PROBE, s_hint, probe_get, NULL, GL_GENERATE_MIPMAP_HINT,
     GL_GENERATE_MIPMAP_HINT},
    {"glLineWidth", "1 / 3", 0, s_linewidth},
    {"glPointSize", "1 / 5", 0, s_pointsize},
    {"glPolygonMode", "FRONT_AND_BACK FILL / LINE", 0, s_polymode},
    {"glPolygonMode", "FRONT LINE / POINT", U_LIT, s_polymode_front},
    {"glScissor", "two boxes", U_SCISSOR | CLEARS, s_scissor},
    {"glLineStipple", "1 0xF0F0 / 3 0x5555", 0, s_linestipple, NULL, u_linestipple},
    {"glPolygonStipple", "two patterns", 0, s_polystipple, NULL, u_polystipple},
    {"glShadeModel", "GL_SMOOTH / GL_FLAT", 0, s_shade},
    {"glPolygonOffset", "0 0 / 2 8", U_DEPTH, s_polyoffset, NULL, u_polyoffset},
    {"glViewport", "full / inset", 0, s_viewport},
    {"glDepthRange", "0 1 / 0.3 0.6", U_DEPTH, s_depthrange},
    {"glClipPlane", "GL_CLIP_PLANE0 two planes", 0, s_clipplane, NULL, u_clip0},
    {"glPointParameterf", "GL_POINT_SIZE_MIN 0 / 6", 0, s_pointparam_f, NULL, u_pointsize3},
    {"glPointParameterfv", "GL_POINT_DISTANCE_ATTENUATION", 0, s_pointparam_fv, NULL, u_pointsize3},
    {"glPointParameteri", "GL_POINT_SIZE_MAX 64 / 2", 0, s_pointparam_i, NULL, u_pointsize3},
    {"glPointParameteriv", "GL_POINT_SIZE_MIN 0 / 5", 0, s_pointparam_iv, NULL, u_pointsize3},
    {"glPointParameterf", "GL_POINT_FADE_THRESHOLD_SIZE 1 / 3", PROBE, s_pointfade, probe_get, NULL, 0,
     GL_POINT_FADE_THRESHOLD_SIZE},
    /* fragment operations and buffers */
    {"glClearColor", "two colors", 0, s_clearcolor},
    {"glClearStencil", "0 / 5", 0, s_clearstencil},
    {"glClearDepth", "1 / 0.5", U_DEPTH, s_cleardepth},
    {"glClearAccum", "zero / color", S_ACCUM, s_clearaccum},
    {"glClearIndex", "0 / 5", PROBE, s_clearindex, probe_get, NULL, 0, GL_INDEX_CLEAR_VALUE},
    {"glIndexMask", "all / 0x0F", PROBE, s_indexmask, probe_get, NULL, 0, GL_INDEX_WRITEMASK},
    {"glStencilMask", "0xFF / 0x02", U_STENCIL | CLEARS, s_stencilmask},
    {"glColorMask", "all / red+blue", CLEARS, s_colormask},
    {"glDepthMask", "TRUE / FALSE", U_DEPTH | CLEARS, s_depthmask},
    {"glBlendFunc", "SRC_ALPHA,1-SRC_ALPHA / ONE,ONE", U_BLEND, s_blendfunc},
    {"glBlendFuncSeparate", "two function sets", U_BLEND, s_blendfuncsep},
    {"glBlendColor", "two colors", U_BLEND, s_blendcolor, NULL, u_blendconst},
    {"glBlendEquation", "FUNC_ADD / FUNC_REVERSE_SUBTRACT", U_BLEND, s_blendeq},
    {"glBlendEquation", "MIN / MAX", U_BLEND, s_blendeq_minmax},
    {"glLogicOp", "COPY / XOR", 0, s_logicop, NULL, u_logic},
    {"glLogicOp", "AND / OR_INVERTED", 0, s_logicop2, NULL, u_logic},
    {"glStencilFunc", "ALWAYS 1 / EQUAL 0", U_STENCIL, s_stencilfunc},
    {"glStencilOp", "INCR / INVERT", U_STENCIL, s_stencilop},
    {"glDepthFunc", "LESS / GREATER", U_DEPTH, s_depthfunc},
    {"glDepthFunc", "LEQUAL / ALWAYS", U_DEPTH, s_depthfunc2},
    {"glAlphaFunc", "GREATER 0.7 / LESS 0.7", 0, s_alphafunc, NULL, u_alpha},
    {"glDrawBuffer", "GL_FRONT / GL_NONE", CLEARS, s_drawbuffer},
    {"glReadBuffer", "GL_FRONT / GL_FRONT_LEFT", PROBE | S_COPY, s_readbuffer, probe_get, NULL, 0, GL_READ_BUFFER},
    {"glSampleCoverage", "1 FALSE / 0.5 TRUE", PROBE, s_samplecoverage, probe_get, NULL, 0, GL_SAMPLE_COVERAGE_VALUE},
    {"glListBase", "0 / 2", S_LISTS, s_listbase},
    /* lighting */
    {"glColorMaterial", "AMBIENT_AND_DIFFUSE / EMISSION", U_LIT, s_colormaterial},
    {"glLightfv", "GL_POSITION", U_LIT, s_light_pos},
    {"glLightfv", "GL_DIFFUSE", U_LIT, s_light_dif},
    {"glLightf", "GL_SPOT_CUTOFF 180 / 20", U_LIT, s_light_cutoff, NULL, u_spot},
    {"glLighti", "GL_SPOT_EXPONENT 0 / 40", U_LIT, s_light_exp, NULL, u_spot60},
    {"glLightiv", "GL_AMBIENT", U_LIT, s_light_amb_iv},
    {"glLightf", "GL_CONSTANT_ATTENUATION 1 / 3", U_LIT, s_light_atten, NULL, u_spot},
    {"glLightModeli", "GL_LIGHT_MODEL_COLOR_CONTROL lit textured", U_LIT | U_TEX | U_DEPTH, s_lm_cc_i, NULL, u_texmod},
    {"glLightModelf", "GL_LIGHT_MODEL_COLOR_CONTROL lit textured fogged", U_LIT | U_TEX | U_FOG, s_lm_cc_f, NULL,
     u_texmod},
    {"glLightModelfv", "GL_LIGHT_MODEL_COLOR_CONTROL lit textured", U_LIT | U_TEX, s_lm_cc_fv, NULL, u_texmod},
    {"glLightModeliv", "GL_LIGHT_MODEL_COLOR_CONTROL lit", U_LIT, s_lm_cc_iv},
    {"glLightModelf", "GL_LIGHT_MODEL_LOCAL_VIEWER", U_LIT, s_lm_local},
    {"glLightModelfv", "GL_LIGHT_MODEL_AMBIENT", U_LIT, s_lm_amb},
    {"glLightModeliv", "GL_LIGHT_MODEL_TWO_SIDE", U_LIT, s_lm_twoside},
    {"glLightModeli", "GL_LIGHT_MODEL_TWO_SIDE", U_LIT, s_lm_twoside_i},
    {"glMaterialf", "GL_SHININESS 5 / 60", U_LIT, s_mat_shin_f},
    {"glMaterialfv", "GL_FRONT GL_DIFFUSE", U_LIT, s_mat_dif_fv},
    {"glMateriali", "GL_SHININESS 2 / 100", U_LIT, s_mat_shin_i},
    {"glMaterialiv", "GL_EMISSION", U_LIT, s_mat_emi_iv},
    /* fog */
    {"glFogi", "GL_FOG_MODE LINEAR / EXP2", U_FOG, s_fog_mode},
    {"glFogf", "GL_FOG_DENSITY 0.3 / 1.2", U_FOG, s_fog_density, NULL, u_fogexp},
    {"glFogfv", "GL_FOG_COLOR", U_FOG, s_fog_color},
    {"glFogiv", "GL_FOG_COORD_SRC", U_FOG, s_fog_src},
    {"glFogf", "GL_FOG_START 0.8 / 1.8", U_FOG, s_fog_start},
    {"glFogi", "GL_FOG_END 4 / 2", U_FOG, s_fog_end_i},
    /* texturing */
    {"glTexParameteri", "GL_TEXTURE_MAG_FILTER", U_TEX, s_tp_mag},
    {"glTexParameterf", "GL_TEXTURE_WRAP_S", U_TEX | U_TEXSCALE, s_tp_wrap},
    {"glTexParameterfv", "GL_TEXTURE_BORDER_COLOR", U_TEX | U_TEXSCALE, s_tp_border, NULL, u_clampborder},
    {"glTexParameteriv", "GL_TEXTURE_MIN_FILTER", U_TEX | U_TEXMIN, s_tp_min},
    {"glTexParameterf", "GL_TEXTURE_MAX_LEVEL", U_TEX | U_TEXMIN, s_tp_maxlevel, NULL, u_mipnearest},
    {"glTexParameteri", "GL_TEXTURE_BASE_LEVEL", U_TEX, s_tp_baselevel},
    {"glTexParameterf", "GL_TEXTURE_MIN_LOD", U_TEX | U_TEXMIN, s_tp_minlod, NULL, u_mipnearest},
    {"glTexParameteri", "GL_TEXTURE_WRAP_T", U_TEX | U_TEXSCALE, s_tp_wrap_t},
    {"glTexImage1D", "two images", U_TEX1D | NO_PUSH, s_teximage1d},
    {"glTexImage2D", "two images", U_TEX | NO_PUSH, s_teximage2d},
    {"glTexImage2D", "8x8 / 4x4", U_TEX | NO_PUSH, s_teximage2d_size},
    {"glTexImage3D", "two images", U_TEX3D | NO_PUSH, s_teximage3d},
    {"glTexSubImage1D", "two images", U_TEX1D | NO_PUSH, s_texsub1d},
    {"glTexSubImage2D", "two images", U_TEX | NO_PUSH, s_texsub2d},
    {"glTexSubImage3D", "two images", U_TEX3D | NO_PUSH, s_texsub3d},
    {"glCopyTexImage1D", "two sources", U_TEX1D | NO_PUSH, s_copytex1d},
    {"glCopyTexImage2D", "two sources", U_TEX | NO_PUSH, s_copytex2d},
    {"glCopyTexSubImage1D", "two sources", U_TEX1D | NO_PUSH, s_copytexsub1d},
    {"glCopyTexSubImage2D", "two sources", U_TEX | NO_PUSH, s_copytexsub2d},
    {"glCopyTexSubImage3D", "two sources", U_TEX3D | NO_PUSH, s_copytexsub3d},
    {"glBindTexture", "GL_TEXTURE_2D 1 / 5", U_TEX, s_bindtex},
    {"glBindTexture", "GL_TEXTURE_CUBE_MAP 4 / 0", U_TEX, s_bindtex_cube, NULL, u_cube},
    {"glDeleteTextures", "bound texture kept / deleted", U_TEX | NO_PUSH | NO_LIST, s_deletetex},
    {"glPrioritizeTextures", "1 / 0.25", PROBE, s_prioritize, probe_priority},
    {"glActiveTexture", "GL_TEXTURE0 / GL_TEXTURE1", PROBE, s_activetex, probe_get, NULL, 0, GL_ACTIVE_TEXTURE},
    {"glActiveTexture", "which unit glTexEnv sets", U_TEX | U_TEX1, s_activetex_env},
    {"glTexEnvi", "GL_TEXTURE_ENV_MODE MODULATE / DECAL", U_TEX | U_LIT, s_texenv_i},
    {"glTexEnvf", "GL_TEXTURE_ENV_MODE REPLACE / ADD", U_TEX, s_texenv_f},
    {"glTexEnvfv", "GL_TEXTURE_ENV_COLOR", U_TEX, s_texenv_color, NULL, u_envblend},
    {"glTexEnviv", "GL_COMBINE_RGB", U_TEX, s_texenv_combine, NULL, u_envcombine},
    {"glTexEnvf", "GL_TEXTURE_LOD_BIAS", U_TEX | U_TEXMIN, s_texenv_lodbias, NULL, u_mipnearest},
    {"glTexGeni", "S mode OBJECT / EYE", U_TEX, s_texgen_i, NULL, u_texgen},
    {"glTexGenf", "T mode OBJECT / SPHERE", U_TEX, s_texgen_f, NULL, u_texgen},
    {"glTexGend", "S mode EYE / SPHERE", U_TEX, s_texgen_d, NULL, u_texgen},
    {"glTexGendv", "S object plane", U_TEX, s_texgen_dv, NULL, u_texgen},
    {"glTexGenfv", "T eye plane", U_TEX, s_texgen_fv, NULL, u_texgen_eye_t},
    {"glTexGeniv", "S object plane", U_TEX, s_texgen_iv, NULL, u_texgen},
    /* evaluators: maps are not attribute state (GL_EVAL_BIT holds enables and grids) */
    {"glMap1f", "MAP1_VERTEX_3", U_EVAL | S_EVAL | NO_PUSH, s_map1f},
    {"glMap1d", "MAP1_COLOR_4", U_EVAL | S_EVAL | NO_PUSH, s_map1d, NULL, u_map1color},
    {"glMap2f", "MAP2_VERTEX_3", U_EVAL | S_EVAL | NO_PUSH, s_map2f},
    {"glMap2d", "MAP2_COLOR_4", U_EVAL | S_EVAL | NO_PUSH, s_map2d, NULL, u_map2color},
    {"glMapGrid1f", "two grids", U_EVAL | S_EVAL, s_mapgrid1f},
    {"glMapGrid1d", "two grids", U_EVAL | S_EVAL, s_mapgrid1d},
    {"glMapGrid2f", "two grids", U_EVAL | S_EVAL, s_mapgrid2f},
    {"glMapGrid2d", "two grids", U_EVAL | S_EVAL, s_mapgrid2d},
    /* pixels: the maps are not attribute state */
    {"glPixelZoom", "1 1 / 2 1.5", S_PIXELS, s_pixelzoom},
    {"glPixelTransferf", "GL_RED_SCALE", S_PIXELS, s_pt_redscale},
    {"glPixelTransferf", "GL_GREEN_BIAS", S_PIXELS | S_COPY, s_pt_greenbias},
    {"glPixelTransferi", "GL_MAP_COLOR", S_PIXELS, s_pt_mapcolor, NULL, u_maps},
    {"glPixelMapfv", "GL_PIXEL_MAP_R_TO_R", S_PIXELS | NO_PUSH, s_pixelmap_fv, NULL, u_mapcolor},
    {"glPixelMapuiv", "GL_PIXEL_MAP_G_TO_G", S_PIXELS | NO_PUSH, s_pixelmap_uiv, NULL, u_mapcolor},
    {"glPixelMapusv", "GL_PIXEL_MAP_B_TO_B", S_PIXELS | NO_PUSH, s_pixelmap_usv, NULL, u_mapcolor},
    {"glPixelStorei", "GL_UNPACK_ROW_LENGTH 0 / 8", S_PIXELS, s_ps_rowlength},
    {"glPixelStoref", "GL_UNPACK_SKIP_PIXELS 0 / 2", S_PIXELS, s_ps_skippixels},
    {"glPixelStorei", "GL_UNPACK_ALIGNMENT 1 / 4 (glBitmap)", S_PIXELS, s_ps_unpackalign},
    {"glPixelStorei", "GL_UNPACK_LSB_FIRST (glBitmap)", S_PIXELS, s_ps_lsbfirst},
    {"glPixelStorei", "GL_PACK_ALIGNMENT 4 / 1", S_READBACK, s_ps_packalign},
    {"glPixelStoref", "GL_PACK_ROW_LENGTH 0 / 7", S_READBACK, s_ps_packrow},
    /* matrices: not attribute state */
    {"glMatrixMode", "MODELVIEW / TEXTURE", U_TEX | NO_PUSH, s_matrixmode},
    {"glLoadIdentity", "texture matrix", U_TEX | NO_PUSH, s_loadidentity},
    {"glLoadMatrixf", "two translations", NO_PUSH, s_loadmatrixf},
    {"glLoadMatrixd", "shear", NO_PUSH, s_loadmatrixd},
    {"glMultMatrixf", "two scales", NO_PUSH, s_multmatrixf},
    {"glMultMatrixd", "two matrices", NO_PUSH, s_multmatrixd},
    {"glRotatef", "10 / -35", NO_PUSH, s_rotatef},
    {"glRotated", "5 / 40", U_LIT | NO_PUSH, s_rotated},
    {"glScalef", "two scales", NO_PUSH, s_scalef},
    {"glScaled", "two scales", NO_PUSH, s_scaled},
    {"glTranslatef", "two translations", NO_PUSH, s_translatef},
    {"glTranslated", "two translations", U_DEPTH | NO_PUSH, s_translated},
    {"glFrustum", "two frusta", NO_PUSH, s_frustum},
    {"glOrtho", "two boxes", NO_PUSH, s_ortho},
    {"glLoadTransposeMatrixf", "two matrices", NO_PUSH, s_loadtransposef},
    {"glLoadTransposeMatrixd", "two matrices", NO_PUSH, s_loadtransposed},
    {"glMultTransposeMatrixf", "two matrices", NO_PUSH, s_multtransposef},
    {"glMultTransposeMatrixd", "two matrices", NO_PUSH, s_multtransposed},
    /* vertex arrays and buffer objects */
    {"glVertexPointer", "3 floats / 2 floats stride 12", U_ARRAYS | S_ARRAYS | U_DEPTH, s_vertexptr},
    {"glColorPointer", "4 floats / 3 ubytes", U_ARRAYS | S_ARRAYS, s_colorptr},
    {"glNormalPointer", "two arrays", U_ARRAYS | S_ARRAYS | U_LIT, s_normalptr, NULL, u_normalarr},
    {"glTexCoordPointer", "two arrays", U_ARRAYS | S_ARRAYS | U_TEX, s_texcoordptr, NULL, u_texarr},
    {"glEdgeFlagPointer", "two arrays", U_ARRAYS | S_ARRAYS | U_POLY_LINE, s_edgeptr, NULL, u_edgearr},
    {"glIndexPointer", "GL_SHORT / GL_FLOAT stride 4", PROBE, s_indexptr, probe_index_array},
    {"glFogCoordPointer", "two arrays", U_ARRAYS | S_ARRAYS | U_FOG_COORD, s_fogptr, NULL, u_fogarr},
    {"glSecondaryColorPointer", "two arrays", U_ARRAYS | S_ARRAYS | U_COLOR_SUM, s_secondaryptr, NULL, u_secarr},
    {"glInterleavedArrays", "GL_V3F / GL_C3F_V3F", S_ARRAYS, s_interleaved},
    {"glEnableClientState glDisableClientState", "GL_COLOR_ARRAY", S_ARRAYS, s_clientstate, NULL, u_vertexarr},
    {"glEnableClientState glDisableClientState", "GL_NORMAL_ARRAY", U_ARRAYS | S_ARRAYS | U_LIT, s_clientstate_normal},
    {"glClientActiveTexture", "GL_TEXTURE0 / GL_TEXTURE1", U_ARRAYS | S_ARRAYS | U_TEX | U_TEX1, s_clientactive},
    {"glBindBuffer", "GL_ELEMENT_ARRAY_BUFFER 2 / 3", U_ARRAYS | S_ELEMENTS, s_bindbuffer_elements},
    {"glBindBuffer", "GL_ARRAY_BUFFER 1 / 4 for glVertexPointer", U_ARRAYS | S_ARRAYS, s_bindbuffer_array},
    {"glBufferData", "two vertex sets", U_ARRAYS | S_ARRAYS | NO_PUSH, s_bufferdata, NULL, u_vbo1},
    {"glBufferSubData", "two vertex sets", U_ARRAYS | S_ARRAYS | NO_PUSH, s_buffersubdata, NULL, u_vbo1},
    {"glMapBuffer glUnmapBuffer", "two vertex sets", U_ARRAYS | S_ARRAYS | NO_PUSH, s_mapbuffer, NULL, u_vbo1},
    {"glDeleteBuffers", "bound buffer kept / deleted", PROBE | NO_PUSH, s_deletebuffer, probe_get, NULL, 0,
     GL_ARRAY_BUFFER_BINDING},
};

/* ---- glEnable / glDisable, one case per capability ---- */
SET(s_cap) { v ? glEnable(ARG) : glDisable(ARG); }
SET(s_cap_colormaterial) {
    GLfloat amb[4] = {0.2f, 0.2f, 0.2f, 1}, dif[4] = {0.8f, 0.8f, 0.8f, 1};
    glDisable(GL_COLOR_MATERIAL);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, amb); /* what enabling replaced */
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, dif);
    if (v) glEnable(GL_COLOR_MATERIAL);
}
SET(s_cap_unit1) {
    glActiveTexture(GL_TEXTURE1);
    v ? glEnable(GL_TEXTURE_2D) : glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
}
static void u_alpha_ref(void) { glAlphaFunc(GL_GREATER, 0.7f); }
static void u_blendfunc(void) { glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA); }
static void u_clip5(void) {
    GLdouble p[4] = {-0.4, 1, 0, 0.1};
    glClipPlane(GL_CLIP_PLANE5, p);
}
static void u_clip0plane(void) {
    GLdouble p[4] = {1, 0.5, 0, 0.1};
    glClipPlane(GL_CLIP_PLANE0, p);
}
static void u_xor(void) { glLogicOp(GL_XOR); }
static void u_lighting(void) { glEnable(GL_LIGHTING); }
static void u_stipple_line(void) { glLineStipple(2, 0x0F0F); }
static void u_stipple_poly(void) { glPolygonStipple(stipple_a); }
static void u_nonuniform(void) { glScalef(1, 1, 0.3f); }
static void u_uniform(void) { glScalef(0.5f, 0.5f, 0.5f); }
static void u_pointsize4(void) { glPointSize(4); }
static void u_offset(void) { glPolygonOffset(4, 8); }
static void u_offset_line(void) {
    glPolygonOffset(4, 8);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
}
static void u_offset_point(void) {
    glPolygonOffset(4, 8);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glPointSize(2);
}
static void u_scissorbox(void) { glScissor(4, 4, 16, 16); }
static void u_stencil_eq(void) {
    glStencilFunc(GL_EQUAL, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
}
static void u_gen_r(void) {
    GLfloat p[4] = {0, 0, 1, 0.5f};
    glTexGenfv(GL_R, GL_OBJECT_PLANE, p);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
}
static void u_gen_q(void) {
    GLfloat p[4] = {0, 0, 0, 2};
    glTexGenfv(GL_Q, GL_OBJECT_PLANE, p);
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
}
static void u_map1v(void) { glEnable(GL_MAP1_VERTEX_3); }
static void u_map2v(void) { glEnable(GL_MAP2_VERTEX_3); }
static void u_map2v_lit(void) {
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
}

#define CAP(c, f, setup) {"glEnable glDisable", #c, (f), s_cap, NULL, setup, c}
#define CAP_PROBE(c) {"glEnable glDisable", #c, PROBE, s_cap, probe_enabled, NULL, c, c}
static const Case CAP_CASES[] = {
    CAP(GL_ALPHA_TEST, 0, u_alpha_ref),
    CAP(GL_AUTO_NORMAL, S_EVAL, u_map2v_lit),
    CAP(GL_BLEND, 0, u_blendfunc),
    CAP(GL_CLIP_PLANE0, 0, u_clip0plane),
    CAP(GL_CLIP_PLANE5, 0, u_clip5),
    CAP(GL_COLOR_LOGIC_OP, 0, u_xor),
    {"glEnable glDisable", "GL_COLOR_MATERIAL", U_LIT, s_cap_colormaterial},
    CAP(GL_COLOR_SUM, 0, NULL),
    CAP(GL_CULL_FACE, 0, NULL),
    CAP(GL_DEPTH_TEST, 0, NULL),
    CAP_PROBE(GL_DITHER),
    CAP(GL_FOG, 0, NULL),
    CAP(GL_LIGHT0, 0, u_lighting),
    CAP(GL_LIGHT7, 0, u_lighting),
    CAP(GL_LIGHTING, 0, NULL),
    CAP(GL_LINE_SMOOTH, 0, NULL),
    CAP(GL_LINE_STIPPLE, 0, u_stipple_line),
    CAP(GL_MAP1_VERTEX_3, S_EVAL, NULL),
    CAP(GL_MAP1_COLOR_4, S_EVAL, u_map1v),
    CAP(GL_MAP2_VERTEX_3, S_EVAL, NULL),
    CAP(GL_MAP2_VERTEX_4, S_EVAL, NULL),
    CAP(GL_MAP2_COLOR_4, S_EVAL, u_map2v),
    CAP(GL_MAP2_NORMAL, S_EVAL, u_map2v_lit),
    CAP(GL_MAP2_TEXTURE_COORD_2, S_EVAL | U_TEX, u_map2v),
    CAP(GL_NORMALIZE, U_LIT, u_nonuniform),
    CAP(GL_RESCALE_NORMAL, U_LIT, u_uniform),
    CAP(GL_POINT_SMOOTH, 0, u_pointsize4),
    CAP(GL_POLYGON_OFFSET_FILL, U_DEPTH, u_offset),
    CAP(GL_POLYGON_OFFSET_LINE, U_DEPTH, u_offset_line),
    CAP(GL_POLYGON_OFFSET_POINT, U_DEPTH, u_offset_point),
    CAP(GL_POLYGON_SMOOTH, 0, NULL),
    CAP(GL_POLYGON_STIPPLE, 0, u_stipple_poly),
    CAP(GL_SCISSOR_TEST, CLEARS, u_scissorbox),
    CAP(GL_STENCIL_TEST, 0, u_stencil_eq),
    CAP(GL_TEXTURE_1D, 0, NULL),
    CAP(GL_TEXTURE_2D, 0, NULL),
    CAP(GL_TEXTURE_3D, U_TEX, NULL),
    CAP(GL_TEXTURE_CUBE_MAP, U_TEX, NULL),
    CAP(GL_TEXTURE_GEN_S, U_TEX | U_TEXSCALE, NULL),
    CAP(GL_TEXTURE_GEN_T, U_TEX, NULL),
    CAP(GL_TEXTURE_GEN_R, U_TEX3D, u_gen_r),
    CAP(GL_TEXTURE_GEN_Q, U_TEX, u_gen_q),
    {"glEnable glDisable", "GL_TEXTURE_2D on unit 1", U_TEX, s_cap_unit1},
    CAP_PROBE(GL_MULTISAMPLE),
    CAP_PROBE(GL_SAMPLE_ALPHA_TO_COVERAGE),
    CAP_PROBE(GL_SAMPLE_ALPHA_TO_ONE),
    CAP_PROBE(GL_SAMPLE_COVERAGE),
    CAP_PROBE(GL_INDEX_LOGIC_OP),
};
