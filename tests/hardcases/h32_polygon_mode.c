/* H32: polygon mode GL_LINE / GL_POINT vs edge flags and clip-introduced edges (2.6.2, 2.12,
 * 3.5.4, 3.5.5), pixel ortho. Square A = (10.5,10.5), B = (50.5,10.5), C = (50.5,50.5),
 * D = (10.5,50.5): pixel-centre corners, so each edge's diamond-exit fragments are exact:
 * A->B: y 10, x 10..49; B->C: x 50, y 10..49; C->D: y 50, x 50..11; D->A: x 10, y 50..11;
 * together the 160-pixel outline, each pixel once. Hit counts come from drawing each
 * primitive alone and summing (harness.h).
 * [MUST] (a) GL_QUADS in LINE mode: the outline, no diagonal. (b) GL_TRIANGLES with edge
 * flags hiding the diagonal: the outline, each pixel once, nothing on the diagonal. (c) the
 * same square as a strip: edge flags ignored, the diagonal is drawn. (d) clip plane
 * x <= 32.3 on (a): the new edge (column 32) is drawn, nothing beyond; on (b): the cut-off
 * diagonal keeps its FALSE flag (not drawn) while both new edges are drawn. (e) POINT mode
 * on (b): each corner exactly once, nothing else. (f) culling before polygon mode; per-face
 * modes. (g) offset enables per mode (depth readback). */
#include "harness.h"

static unsigned char img[HC_N * 4];

static void read_cov(unsigned char *cov) {
    hc_read_rgba(img);
    hc_coverage(img, cov);
}

#define AX 10.5f
#define AY 10.5f
#define BX 50.5f
#define BY 10.5f
#define CX 50.5f
#define CY 50.5f
#define DX 10.5f
#define DY 50.5f

static int outline(int x, int y) {
    return ((y == 10 || y == 50) && x >= 10 && x <= 50) || ((x == 10 || x == 50) && y >= 10 && y <= 50);
}

/* T1 = (A, B, C) with C's flag FALSE; T2 = (A, C, D) with A's flag FALSE. */
static void tri_flagged(int which) {
    glBegin(GL_TRIANGLES);
    if (which & 1) {
        glEdgeFlag(GL_TRUE);
        glVertex2f(AX, AY);
        glVertex2f(BX, BY);
        glEdgeFlag(GL_FALSE);
        glVertex2f(CX, CY);
    }
    if (which & 2) {
        glEdgeFlag(GL_FALSE);
        glVertex2f(AX, AY);
        glEdgeFlag(GL_TRUE);
        glVertex2f(CX, CY);
        glVertex2f(DX, DY);
    }
    glEnd();
    glEdgeFlag(GL_TRUE);
}

static void quad(void) {
    glBegin(GL_QUADS);
    glVertex2f(AX, AY);
    glVertex2f(BX, BY);
    glVertex2f(CX, CY);
    glVertex2f(DX, DY);
    glEnd();
}

static void draw_tri_one(void *ud, int i) {
    (void)ud;
    tri_flagged(1 << i);
}

/* Two triangles share the diagonal, so they cannot share a pass: count them one by one. */
static void count_tris(unsigned short *cnt) {
    double bb[2][4] = {{0, 0, 64, 64}, {0, 0, 64, 64}};
    hc_count_hits(2, (const double(*)[4])bb, draw_tri_one, NULL, cnt);
}

int main(void) {
    hc_begin();
    static unsigned char cov[HC_N];
    static unsigned short cnt[HC_N];
    glColor4ub(255, 255, 255, 255);

    /* (a) */
    {
        hc_result r;
        hc_res_init(&r, "H32-a-quad-line");
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        hc_clear(0, 0, 0, 0, 1);
        quad();
        read_cov(cov);
        long bad = 0, diag = 0;
        for (int i = 0; i < HC_N; i++) {
            int x = i % HC_W, y = i / HC_W;
            bad += cov[i] != outline(x, y);
            if (cov[i] && !outline(x, y) && abs(x - y) <= 1) diag++;
        }
        GLint pm[2] = {0, 0};
        glGetIntegerv(GL_POLYGON_MODE, pm);
        hc_extra(&r, "\"mismatch\":%ld,\"diagonal\":%ld,\"GL_POLYGON_MODE\":[\"0x%04x\",\"0x%04x\"]",
                 bad, diag, pm[0], pm[1]);
        hc_must(&r, pm[0] == GL_LINE && pm[1] == GL_LINE, "GL_POLYGON_MODE query");
        hc_must(&r, bad == 0, "outline differs");
        hc_no_error(&r);
        report(&r);
    }
    /* (b) */
    {
        hc_result r;
        hc_res_init(&r, "H32-b-edge-flags");
        count_tris(cnt);
        long bad = 0, notone = 0, diag = 0;
        for (int i = 0; i < HC_N; i++) {
            int x = i % HC_W, y = i / HC_W;
            bad += (cnt[i] > 0) != outline(x, y);
            if (outline(x, y) && cnt[i] != 1) notone++;
            if (cnt[i] && !outline(x, y)) diag++;
        }
        GLboolean ef = GL_FALSE;
        glEdgeFlag(GL_FALSE);
        glGetBooleanv(GL_EDGE_FLAG, &ef);
        glEdgeFlag(GL_TRUE);
        hc_extra(&r, "\"mismatch\":%ld,\"outline_count_not_one\":%ld,\"off_outline\":%ld,"
                 "\"GL_EDGE_FLAG_after_false\":%d", bad, notone, diag, ef);
        hc_must(&r, ef == GL_FALSE, "GL_EDGE_FLAG query");
        hc_must(&r, diag == 0, "hidden diagonal drawn");
        hc_must(&r, bad == 0 && notone == 0, "outline not exactly once");
        /* whole draw (both triangles in one Begin/End) has the same coverage */
        hc_clear(0, 0, 0, 0, 1);
        tri_flagged(3);
        read_cov(cov);
        long whole = 0;
        for (int i = 0; i < HC_N; i++) whole += cov[i] != (cnt[i] > 0);
        hc_extra(&r, "\"whole_vs_sum\":%ld", whole);
        hc_must(&r, whole == 0, "one-draw coverage differs");
        hc_no_error(&r);
        report(&r);
    }
    /* (c) strip: A, B, D, C; flags FALSE are ignored, the diagonal B-D is drawn. */
    {
        hc_result r;
        hc_res_init(&r, "H32-c-strip-ignores-flags");
        hc_clear(0, 0, 0, 0, 1);
        glEdgeFlag(GL_FALSE);
        glBegin(GL_TRIANGLE_STRIP);
        glVertex2f(AX, AY);
        glVertex2f(BX, BY);
        glVertex2f(DX, DY);
        glVertex2f(CX, CY);
        glEnd();
        glEdgeFlag(GL_TRUE);
        read_cov(cov);
        /* Diagonal B-D: centres on x + y = 61 => pixels x + y = 60, x = 11..49. Its direction
         * within each triangle is implementation-chosen, so the end pixels are not checked. */
        long diag_missing = 0, edge_missing = 0, stray = 0;
        for (int x = 12; x <= 48; x++) diag_missing += !cov[(60 - x) * HC_W + x];
        for (int k = 12; k <= 48; k++) {
            edge_missing += !cov[10 * HC_W + k] + !cov[50 * HC_W + k];
            edge_missing += !cov[k * HC_W + 10] + !cov[k * HC_W + 50];
        }
        for (int i = 0; i < HC_N; i++) {
            int x = i % HC_W, y = i / HC_W;
            int near = x >= 9 && x <= 51 && y >= 9 && y <= 51 &&
                       (x <= 11 || x >= 49 || y <= 11 || y >= 49 || abs(x + y - 60) <= 1);
            if (cov[i] && !near) stray++;
        }
        /* fan around A: A, B, C, D; diagonal A-C drawn */
        hc_clear(0, 0, 0, 0, 1);
        glEdgeFlag(GL_FALSE);
        glBegin(GL_TRIANGLE_FAN);
        glVertex2f(AX, AY);
        glVertex2f(BX, BY);
        glVertex2f(CX, CY);
        glVertex2f(DX, DY);
        glEnd();
        glEdgeFlag(GL_TRUE);
        read_cov(cov);
        long fan_diag_missing = 0;
        for (int k = 12; k <= 48; k++) fan_diag_missing += !cov[k * HC_W + k];
        hc_extra(&r, "\"diagonal_missing\":%ld,\"edge_missing\":%ld,\"stray\":%ld,"
                 "\"fan_diagonal_missing\":%ld", diag_missing, edge_missing, stray, fan_diag_missing);
        hc_must(&r, diag_missing == 0, "strip diagonal not drawn");
        hc_must(&r, fan_diag_missing == 0, "fan diagonal not drawn");
        hc_must(&r, edge_missing == 0, "strip outline incomplete");
        hc_must(&r, stray == 0, "strip: fragments away from the edges");
        hc_no_error(&r);
        report(&r);
    }
    /* (d) clip plane x <= 32.3 on (a) and (b). */
    {
        hc_result r;
        hc_res_init(&r, "H32-d-clip-edge");
        GLdouble pl[4] = {-1, 0, 0, 32.3};
        glClipPlane(GL_CLIP_PLANE0, pl);
        glEnable(GL_CLIP_PLANE0);
        hc_clear(0, 0, 0, 0, 1);
        quad();
        read_cov(cov);
        /* Ideal (edges A->B', B'->C', C'->D, D->A with B' = (32.3, 10.5), C' = (32.3, 50.5)):
         * y 10: x 10..31; x 32: y 10..49; y 50: x 11..32; x 10: y 11..50. */
        long col_missing = 0, beyond = 0, missing = 0, inexact = 0;
        for (int y = 11; y <= 49; y++) col_missing += !cov[y * HC_W + 32];
        for (int k = 12; k <= 30; k++) missing += !cov[10 * HC_W + k] + !cov[50 * HC_W + k];
        for (int k = 12; k <= 48; k++) missing += !cov[k * HC_W + 10];
        for (int i = 0; i < HC_N; i++) {
            int x = i % HC_W, y = i / HC_W;
            if (cov[i] && x >= 34) beyond++;
            int want = (y == 10 && x >= 10 && x <= 31) || (x == 32 && y >= 10 && y <= 49) ||
                       (y == 50 && x >= 11 && x <= 32) || (x == 10 && y >= 11 && y <= 50);
            inexact += cov[i] != want;
        }
        hc_extra(&r, "\"quad_new_edge_missing\":%ld,\"quad_beyond\":%ld,\"quad_missing\":%ld,"
                 "\"quad_vs_ideal\":%ld", col_missing, beyond, missing, inexact);
        hc_must(&r, col_missing == 0, "clip-introduced edge not drawn");
        hc_must(&r, beyond == 0, "fragments beyond the clip plane");
        hc_must(&r, missing == 0, "clipped quad outline incomplete");
        hc_quality(&r, inexact == 0);
        /* (b) clipped: T1 -> A, B', P(32.3, 32.3) with P->A part of the hidden diagonal;
         * T2 -> A, P, C', D with A->P hidden. */
        count_tris(cnt);
        long diag = 0, col2 = 0, beyond2 = 0, dup = 0;
        for (int i = 0; i < HC_N; i++) {
            int x = i % HC_W, y = i / HC_W;
            if (cnt[i] && abs(x - y) <= 1 && x >= 12 && x <= 30) diag++;
            if (cnt[i] && x >= 34) beyond2++;
            if (cnt[i] > 1 && !(x == 32 && y >= 31 && y <= 33)) dup++;
        }
        for (int y = 11; y <= 49; y++)
            if (y < 31 || y > 33) col2 += !cnt[y * HC_W + 32];
        glDisable(GL_CLIP_PLANE0);
        hc_extra(&r, "\"tris_diagonal\":%ld,\"tris_new_edge_missing\":%ld,\"tris_beyond\":%ld,"
                 "\"tris_overlap\":%ld", diag, col2, beyond2, dup);
        hc_must(&r, diag == 0, "cut-off hidden diagonal drawn (lost its FALSE flag)");
        hc_must(&r, col2 == 0, "clip-introduced edges of the triangles not drawn");
        hc_must(&r, beyond2 == 0, "fragments beyond the clip plane (triangles)");
        hc_quality(&r, dup == 0);
        hc_no_error(&r);
        report(&r);
    }
    /* (e) POINT mode on (b): corners once each. */
    {
        hc_result r;
        hc_res_init(&r, "H32-e-point-mode-flags");
        glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
        count_tris(cnt);
        long bad = 0;
        for (int i = 0; i < HC_N; i++) {
            int x = i % HC_W, y = i / HC_W;
            int want = (x == 10 || x == 50) && (y == 10 || y == 50);
            bad += cnt[i] != want;
        }
        /* per triangle: T1 draws A and B, T2 draws C and D */
        hc_clear(0, 0, 0, 0, 1);
        tri_flagged(1);
        read_cov(cov);
        int t1 = cov[10 * HC_W + 10] && cov[10 * HC_W + 50] && !cov[50 * HC_W + 50] &&
                 !cov[50 * HC_W + 10];
        /* and points are size-aware: size 3 gives 3x3 blocks */
        glPointSize(3);
        hc_clear(0, 0, 0, 0, 1);
        tri_flagged(2);
        glPointSize(1);
        read_cov(cov);
        int n3 = 0;
        for (int i = 0; i < HC_N; i++) n3 += cov[i];
        hc_extra(&r, "\"mismatch\":%ld,\"t1_draws_A_B\":%d,\"t2_size3_pixels\":%d", bad, t1, n3);
        hc_must(&r, bad == 0, "POINT mode: corners not exactly once");
        hc_must(&r, t1, "POINT mode: T1 does not draw exactly A and B");
        hc_must(&r, n3 == 18, "POINT mode with size 3: expected two 3x3 blocks");
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        hc_no_error(&r);
        report(&r);
    }
    /* (f) culling first; per-face modes. */
    {
        hc_result r;
        hc_res_init(&r, "H32-f-cull-and-faces");
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
        hc_clear(0, 0, 0, 0, 1);
        glBegin(GL_QUADS); /* CW */
        glVertex2f(AX, AY);
        glVertex2f(DX, DY);
        glVertex2f(CX, CY);
        glVertex2f(BX, BY);
        glEnd();
        read_cov(cov);
        int n_cw = 0;
        for (int i = 0; i < HC_N; i++) n_cw += cov[i];
        hc_clear(0, 0, 0, 0, 1);
        quad(); /* CCW: drawn */
        read_cov(cov);
        int n_ccw = 0;
        for (int i = 0; i < HC_N; i++) n_ccw += cov[i];
        glDisable(GL_CULL_FACE);
        /* FRONT = FILL, BACK = LINE */
        glPolygonMode(GL_FRONT, GL_FILL);
        glPolygonMode(GL_BACK, GL_LINE);
        GLint pm[2] = {0, 0};
        glGetIntegerv(GL_POLYGON_MODE, pm);
        hc_clear(0, 0, 0, 0, 1);
        quad();
        read_cov(cov);
        int n_front = 0;
        for (int i = 0; i < HC_N; i++) n_front += cov[i];
        hc_clear(0, 0, 0, 0, 1);
        glBegin(GL_QUADS);
        glVertex2f(AX, AY);
        glVertex2f(DX, DY);
        glVertex2f(CX, CY);
        glVertex2f(BX, BY);
        glEnd();
        read_cov(cov);
        long back_bad = 0;
        for (int i = 0; i < HC_N; i++) {
            int x = i % HC_W, y = i / HC_W;
            /* back-facing outline: edges in the order A->D->C->B->A; only check that the
             * drawn set is a subset of the outline and covers its interior runs */
            if (cov[i] && !outline(x, y)) back_bad++;
        }
        for (int k = 12; k <= 48; k++)
            back_bad += !cov[10 * HC_W + k] + !cov[50 * HC_W + k] + !cov[k * HC_W + 10] +
                        !cov[k * HC_W + 50];
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        hc_extra(&r, "\"cw_culled_pixels\":%d,\"ccw_line_pixels\":%d,\"front_fill_pixels\":%d,"
                 "\"back_line_bad\":%ld,\"GL_POLYGON_MODE\":[\"0x%04x\",\"0x%04x\"]",
                 n_cw, n_ccw, n_front, back_bad, pm[0], pm[1]);
        hc_must(&r, n_cw == 0, "culled polygon drawn in LINE mode");
        hc_must(&r, n_ccw == 160, "front-facing LINE quad not drawn");
        hc_must(&r, n_front == 40 * 40, "front face not filled");
        hc_must(&r, back_bad == 0, "back face not drawn as an outline");
        hc_must(&r, pm[0] == GL_FILL && pm[1] == GL_LINE, "GL_POLYGON_MODE per face");
        hc_no_error(&r);
        report(&r);
    }
    /* (g) offset enables per mode: plane at z = 0 (z_w = 0.5), units -1000. Offset must
     * apply only in the mode whose enable is on. r >= 1 LSB of the 24-bit buffer, so an
     * applied offset lowers D24 by at least 999. */
    {
        hc_result r;
        hc_res_init(&r, "H32-g-offset-per-mode");
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_ALWAYS);
        glPolygonOffset(0, -1000);
        unsigned int d[3][2]; /* mode x (offset enable for that mode off/on) */
        GLenum modes[3] = {GL_FILL, GL_LINE, GL_POINT};
        GLenum caps[3] = {GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT};
        long wrong = 0;
        for (int m = 0; m < 3; m++)
            for (int on = 0; on < 2; on++) {
                /* enable only the other modes' offsets when on == 0, only this one when 1 */
                for (int c = 0; c < 3; c++)
                    if ((c == m) == (on == 1)) glEnable(caps[c]);
                    else glDisable(caps[c]);
                glPolygonMode(GL_FRONT_AND_BACK, modes[m]);
                hc_clear(0, 0, 0, 0, 1.0);
                quad();
                d[m][on] = hc_read_d24_at(10, 10); /* corner A: on every mode's fragments */
            }
        for (int c = 0; c < 3; c++) glDisable(caps[c]);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        glDepthFunc(GL_LESS);
        glDisable(GL_DEPTH_TEST);
        glPolygonOffset(0, 0);
        for (int m = 0; m < 3; m++) {
            if (labs((long)d[m][0] - 8388608) > 1) wrong++;
            if ((long)d[m][0] - (long)d[m][1] < 999) wrong++;
        }
        hc_extra(&r, "\"fill\":[%u,%u],\"line\":[%u,%u],\"point\":[%u,%u]", d[0][0], d[0][1],
                 d[1][0], d[1][1], d[2][0], d[2][1]);
        hc_must(&r, wrong == 0, "offset applied in the wrong mode or not applied");
        hc_no_error(&r);
        report(&r);
    }
    return hc_end();
}
