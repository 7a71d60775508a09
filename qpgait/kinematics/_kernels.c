/* qpgait's compiled kernels: the small-matrix glue of a knot check and update, in one call each.
 *
 * After pinocchio's pass over the tree, a check of the task errors takes some twenty NumPy calls
 * on 3-vectors and 3x3 matrices (the base pose from the stance foot, the task points in the world,
 * the errors, two matrix logarithms, the block norms). Each call costs about a microsecond of
 * interpreter and dispatch overhead for a few dozen flops. These objects do the same
 * arithmetic in C on the same arrays, bound once by the buffer protocol (no NumPy headers needed):
 *
 *   PoseKernel.run(side, T) -> base pose [R_WB^T; p_WB], task points in base and world coordinates,
 *                            R_world_swing  (qpgait.kinematics.StanceKinematics.update)
 *   ErrorKernel.run(R*, R*) -> the stacked task errors and each 3-row block's norm
 *                            (qpgait.ik.problem.ProblemBuilder.fill_errors + block_norms)
 *   StackKernel.run(which) -> the stacked F-Jacobian / conventional row blocks
 *                            (qpgait.kinematics.StanceKinematics.stacked)
 *
 * Python keeps a NumPy implementation of each (the reference, and the path without a compiler);
 * the tests compare the two.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <string.h>

typedef struct {
    char *p;
    Py_ssize_t s0, s1; /* byte strides of rows, columns (s1 = 0 for vectors) */
} Mat;

#define AT(m, i, j) (*(double *)((m).p + (i) * (m).s0 + (j) * (m).s1))
#define VAT(m, i) (*(double *)((m).p + (i) * (m).s0))

/* bind a float64 buffer of ndim 1 (n) or 2 (r x c); keeps the view in *keep (released later) */
static int bind(PyObject *obj, Mat *m, Py_buffer *keep, int ndim, Py_ssize_t r, Py_ssize_t c, int writable) {
    int flags = PyBUF_STRIDES | PyBUF_FORMAT | (writable ? PyBUF_WRITABLE : 0);
    if (PyObject_GetBuffer(obj, keep, flags) < 0) return -1;
    if (keep->ndim != ndim || strcmp(keep->format ? keep->format : "B", "d") != 0 || keep->shape[0] != r ||
        (ndim == 2 && keep->shape[1] != c)) {
        PyBuffer_Release(keep);
        PyErr_Format(PyExc_ValueError, "kernel: expected a float64 array of %zd dimension(s), shape (%zd%s%zd)",
                     (Py_ssize_t)ndim, r, ndim == 2 ? ", " : "", ndim == 2 ? c : (Py_ssize_t)0);
        return -1;
    }
    m->p = (char *)keep->buf;
    m->s0 = keep->strides[0];
    m->s1 = ndim == 2 ? keep->strides[1] : 0;
    return 0;
}

/* the vector w of the matrix logarithm of rotation R (w = theta * axis), as pinocchio's log3 */
static void log3(const double R[9], double w[3]) {
    double v0 = 0.5 * (R[7] - R[5]), v1 = 0.5 * (R[2] - R[6]), v2 = 0.5 * (R[3] - R[1]); /* sin(t) a */
    double c = 0.5 * (R[0] + R[4] + R[8] - 1.0);
    double s = sqrt(v0 * v0 + v1 * v1 + v2 * v2);
    if (!isfinite(c) || !isfinite(s)) { /* diverged: NaN out, as pin.log3 (the walk loop checks it) */
        w[0] = w[1] = w[2] = NAN;
        return;
    }
    if (c > 1.0) c = 1.0;
    if (c < -1.0) c = -1.0;
    if (c > -0.99) {
        double t = atan2(s, c);
        double f = s > 1e-8 ? t / s : 1.0 + t * t / 6.0; /* theta / sin(theta) */
        w[0] = f * v0;
        w[1] = f * v1;
        w[2] = f * v2;
        return;
    }
    /* near pi: the axis from the symmetric part, (R + R^T)/2 - c I = (1 - c) a a^T; its sign from v */
    double t = atan2(s, c), d = 1.0 - c, a[3];
    double dg[3] = {R[0] - c, R[4] - c, R[8] - c};
    int k = dg[0] >= dg[1] ? (dg[0] >= dg[2] ? 0 : 2) : (dg[1] >= dg[2] ? 1 : 2);
    a[k] = sqrt(dg[k] > 0.0 ? dg[k] / d : 0.0);
    for (int i = 0; i < 3; i++)
        if (i != k) a[i] = 0.5 * (R[3 * i + k] + R[3 * k + i]) / (d * a[k]);
    if (a[0] * v0 + a[1] * v1 + a[2] * v2 < 0.0) t = -t;
    w[0] = t * a[0];
    w[1] = t * a[1];
    w[2] = t * a[2];
}

/* ------------------------------------------------------------------------------- PoseKernel */

#define MAXPTS 32

typedef struct {
    Mat com, pts[MAXPTS], R_bs, p_bs, R_bsw; /* pinocchio's arrays, base coordinates */
    Py_buffer b_com, b_pts[MAXPTS], b_R_bs, b_p_bs, b_R_bsw;
    int npts;
} Side;

typedef struct {
    PyObject_HEAD
    Side side[2];
    Mat affine, Xh, M, W, Rsw;
    Py_buffer b_affine, b_Xh, b_M, b_W, b_Rsw;
    int npos, bound;
} PoseKernel;

static void side_release(Side *s, int npts) {
    PyBuffer_Release(&s->b_com);
    for (int i = 0; i < npts; i++) PyBuffer_Release(&s->b_pts[i]);
    PyBuffer_Release(&s->b_R_bs);
    PyBuffer_Release(&s->b_p_bs);
    PyBuffer_Release(&s->b_R_bsw);
}

static void pose_dealloc(PoseKernel *self) {
    if (self->bound) {
        for (int s = 0; s < 2; s++) side_release(&self->side[s], self->side[s].npts);
        PyBuffer_Release(&self->b_affine);
        PyBuffer_Release(&self->b_Xh);
        PyBuffer_Release(&self->b_M);
        PyBuffer_Release(&self->b_W);
        PyBuffer_Release(&self->b_Rsw);
    }
    Py_TYPE(self)->tp_free((PyObject *)self);
}

static int side_bind(Side *s, PyObject *tup) {
    /* (com (3,), [points (3,)...], R_base_stance (3,3), p_base_stance (3,), R_base_swing (3,3)) */
    PyObject *com, *pts_in, *R_bs, *p_bs, *R_bsw, *pts;
    if (!PyArg_ParseTuple(tup, "OOOOO", &com, &pts_in, &R_bs, &p_bs, &R_bsw)) return -1;
    if (!PyList_Check(pts_in)) {
        PyErr_SetString(PyExc_ValueError, "kernel: points must be a list of at most 32 arrays");
        return -1;
    }
    /* a snapshot holding strong references: an exporter's __buffer__ (PEP 688) may mutate the list */
    pts = PyList_AsTuple(pts_in);
    if (pts == NULL) return -1;
    Py_ssize_t n = PyTuple_GET_SIZE(pts);
    if (n > MAXPTS) {
        Py_DECREF(pts);
        PyErr_SetString(PyExc_ValueError, "kernel: points must be a list of at most 32 arrays");
        return -1;
    }
    s->npts = 0;
    if (bind(com, &s->com, &s->b_com, 1, 3, 0, 0) < 0) goto fail_tuple;
    for (Py_ssize_t i = 0; i < n; i++) {
        if (bind(PyTuple_GET_ITEM(pts, i), &s->pts[i], &s->b_pts[i], 1, 3, 0, 0) < 0) goto fail;
        s->npts++;
    }
    if (bind(R_bs, &s->R_bs, &s->b_R_bs, 2, 3, 3, 0) < 0) goto fail;
    if (bind(p_bs, &s->p_bs, &s->b_p_bs, 1, 3, 0, 0) < 0) goto fail_R;
    if (bind(R_bsw, &s->R_bsw, &s->b_R_bsw, 2, 3, 3, 0) < 0) goto fail_p;
    Py_DECREF(pts); /* the buffers hold their exporters */
    return 0;
fail_p:
    PyBuffer_Release(&s->b_p_bs);
fail_R:
    PyBuffer_Release(&s->b_R_bs);
fail:
    PyBuffer_Release(&s->b_com);
    for (int i = 0; i < s->npts; i++) PyBuffer_Release(&s->b_pts[i]);
fail_tuple:
    Py_DECREF(pts);
    return -1;
}

static int pose_init(PoseKernel *self, PyObject *args, PyObject *kw) {
    if (kw != NULL && PyDict_GET_SIZE(kw) != 0) {
        PyErr_SetString(PyExc_TypeError, "kernel: no keyword arguments");
        return -1;
    }
    PyObject *left, *right, *affine, *Xh, *M, *W, *Rsw;
    if (self->bound) {
        PyErr_SetString(PyExc_RuntimeError, "kernel: already bound");
        return -1;
    }
    if (!PyArg_ParseTuple(args, "OOOOOOO", &left, &right, &affine, &Xh, &M, &W, &Rsw)) return -1;
    if (side_bind(&self->side[0], left) < 0) return -1;
    if (side_bind(&self->side[1], right) < 0) goto fail0;
    int npts = self->side[0].npts;
    if (self->side[1].npts != npts) {
        PyErr_SetString(PyExc_ValueError, "kernel: both sides need the same number of points");
        goto fail1;
    }
    self->npos = npts + 1; /* rows of W: the points, then the whole-robot CoM */
    if (bind(affine, &self->affine, &self->b_affine, 2, 4, 3, 0) < 0) goto fail1;
    if (bind(Xh, &self->Xh, &self->b_Xh, 2, self->npos + 1, 4, 1) < 0) goto fail3;
    if (bind(M, &self->M, &self->b_M, 2, 4, 3, 1) < 0) goto fail4;
    if (bind(W, &self->W, &self->b_W, 2, self->npos, 3, 1) < 0) goto fail5;
    if (bind(Rsw, &self->Rsw, &self->b_Rsw, 2, 3, 3, 1) < 0) goto fail6;
    self->bound = 1;
    return 0;
fail6:
    PyBuffer_Release(&self->b_W);
fail5:
    PyBuffer_Release(&self->b_M);
fail4:
    PyBuffer_Release(&self->b_Xh);
fail3:
    PyBuffer_Release(&self->b_affine);
fail1:
    side_release(&self->side[1], self->side[1].npts);
fail0:
    side_release(&self->side[0], self->side[0].npts);
    return -1;
}

static PyObject *pose_run(PoseKernel *self, PyObject *args) {
    int k;
    PyObject *T_obj;
    if (!PyArg_ParseTuple(args, "iO", &k, &T_obj)) return NULL;
    if (!self->bound || (k != 0 && k != 1)) {
        PyErr_SetString(PyExc_ValueError, "kernel: run(side, T) takes side 0 (left) or 1 (right)");
        return NULL;
    }
    Mat T;
    Py_buffer bT;
    if (bind(T_obj, &T, &bT, 2, 4, 4, 0) < 0) return NULL;
    Side *s = &self->side[k];
    double Rt[3][3], p[3], X[MAXPTS + 2][3];
    /* R_WB^T = R_BS R_WS^T; p_WB = p_WS - R_WB p_BS */
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            double acc = 0.0;
            for (int m = 0; m < 3; m++) acc += AT(s->R_bs, i, m) * AT(T, j, m);
            Rt[i][j] = acc;
        }
    for (int j = 0; j < 3; j++) {
        double acc = 0.0;
        for (int i = 0; i < 3; i++) acc += VAT(s->p_bs, i) * Rt[i][j];
        p[j] = AT(T, j, 3) - acc;
    }
    /* base coordinates: row 0 pinocchio's CoM of joints 1.., the points, the whole-robot CoM */
    for (int j = 0; j < 3; j++) X[0][j] = VAT(s->com, j);
    for (int r = 0; r < s->npts; r++)
        for (int j = 0; j < 3; j++) X[1 + r][j] = VAT(s->pts[r], j);
    int last = s->npts + 1;
    for (int j = 0; j < 3; j++) {
        double acc = AT(self->affine, 3, j);
        for (int i = 0; i < 3; i++) acc += X[0][i] * AT(self->affine, i, j);
        X[last][j] = acc;
    }
    for (int r = 0; r <= last; r++) {
        for (int j = 0; j < 3; j++) AT(self->Xh, r, j) = X[r][j];
        AT(self->Xh, r, 3) = 1.0;
    }
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) AT(self->M, i, j) = Rt[i][j];
        AT(self->M, 3, i) = p[i];
    }
    /* world: W = R_WB x + p_WB for the points and the CoM */
    for (int r = 0; r < self->npos; r++)
        for (int j = 0; j < 3; j++) {
            const double *x = X[1 + r];
            AT(self->W, r, j) = x[0] * Rt[0][j] + x[1] * Rt[1][j] + x[2] * Rt[2][j] + p[j];
        }
    /* R_world_swing = R_WB R_BSw */
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            double acc = 0.0;
            for (int m = 0; m < 3; m++) acc += Rt[m][i] * AT(s->R_bsw, m, j);
            AT(self->Rsw, i, j) = acc;
        }
    PyBuffer_Release(&bT);
    Py_RETURN_NONE;
}

static PyMethodDef pose_methods[] = {
    {"run", (PyCFunction)pose_run, METH_VARARGS,
     "run(side, T_world_stance): base pose, task points and swing rotation (side 0 left, 1 right)."},
    {NULL, NULL, 0, NULL},
};

static PyTypeObject PoseKernelType = {
    PyVarObject_HEAD_INIT(NULL, 0).tp_name = "qpgait.kinematics._kernels.PoseKernel",
    .tp_basicsize = sizeof(PoseKernel),
    .tp_dealloc = (destructor)pose_dealloc,
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc = "PoseKernel(left, right, com_affine, Xh, M, W, R_world_swing)",
    .tp_methods = pose_methods,
    .tp_init = (initproc)pose_init,
    .tp_new = PyType_GenericNew,
};

/* ------------------------------------------------------------------------------ ErrorKernel */

typedef struct {
    PyObject_HEAD
    Mat P, W, Rt, Rsw, E, pos_keep, keep, norms;
    Py_buffer b_P, b_W, b_Rt, b_Rsw, b_E, b_pos_keep, b_keep, b_norms;
    int npos, bound;
} ErrorKernel;

static void error_dealloc(ErrorKernel *self) {
    if (self->bound) {
        Py_buffer *all[] = {&self->b_P,   &self->b_W,        &self->b_Rt,   &self->b_Rsw,
                            &self->b_E,   &self->b_pos_keep, &self->b_keep, &self->b_norms};
        for (size_t i = 0; i < sizeof(all) / sizeof(all[0]); i++) PyBuffer_Release(all[i]);
    }
    Py_TYPE(self)->tp_free((PyObject *)self);
}

static int error_init(ErrorKernel *self, PyObject *args, PyObject *kw) {
    if (kw != NULL && PyDict_GET_SIZE(kw) != 0) {
        PyErr_SetString(PyExc_TypeError, "kernel: no keyword arguments");
        return -1;
    }
    PyObject *P, *W, *Rt, *Rsw, *E, *pos_keep, *keep, *norms;
    if (self->bound) {
        PyErr_SetString(PyExc_RuntimeError, "kernel: already bound");
        return -1;
    }
    if (!PyArg_ParseTuple(args, "OOOOOOOO", &P, &W, &Rt, &Rsw, &E, &pos_keep, &keep, &norms))
        return -1;
    Py_buffer probe;
    if (PyObject_GetBuffer(P, &probe, PyBUF_STRIDES) < 0) return -1;
    Py_ssize_t npos = probe.ndim == 2 ? probe.shape[0] : -1;
    PyBuffer_Release(&probe);
    if (npos < 1 || npos > MAXPTS + 1) {
        PyErr_SetString(PyExc_ValueError, "kernel: P must be (npos, 3), 1 <= npos <= 33");
        return -1;
    }
    self->npos = (int)npos;
    Py_ssize_t n = 3 * (npos + 2);
    struct {
        PyObject *o;
        Mat *m;
        Py_buffer *b;
        int nd;
        Py_ssize_t r, c;
        int w;
    } spec[] = {
        {P, &self->P, &self->b_P, 2, npos, 3, 0},
        {W, &self->W, &self->b_W, 2, npos, 3, 0},
        {Rt, &self->Rt, &self->b_Rt, 2, 3, 3, 0},
        {Rsw, &self->Rsw, &self->b_Rsw, 2, 3, 3, 0},
        {E, &self->E, &self->b_E, 1, n, 0, 1},
        {pos_keep, &self->pos_keep, &self->b_pos_keep, 1, 3 * npos, 0, 0},
        {keep, &self->keep, &self->b_keep, 1, n, 0, 0},
        {norms, &self->norms, &self->b_norms, 1, npos + 2, 0, 1},
    };
    int nspec = (int)(sizeof(spec) / sizeof(spec[0]));
    for (int i = 0; i < nspec; i++) {
        if (bind(spec[i].o, spec[i].m, spec[i].b, spec[i].nd, spec[i].r, spec[i].c, spec[i].w) < 0) {
            for (int j = 0; j < i; j++) PyBuffer_Release(spec[j].b);
            return -1;
        }
    }
    self->bound = 1;
    return 0;
}

/* run(R_base_target, R_swing_target), each a 3x3 rotation or None (no target). Writes E: the
 * position rows (P - W) pos_keep (0 on the rows of tasks without a target), the orientation rows
 * log(R* R^T) (0 without a target); and the norm of each 3-row block of E keep (keep is 0 on the
 * rows outside a task's mask). */
static PyObject *error_run(ErrorKernel *self, PyObject *args) {
    PyObject *targets[2];
    if (!PyArg_ParseTuple(args, "OO", &targets[0], &targets[1])) return NULL;
    if (!self->bound) {
        PyErr_SetString(PyExc_ValueError, "kernel: not bound");
        return NULL;
    }
    int npos = self->npos;
    for (int r = 0; r < npos; r++) {
        double acc = 0.0;
        for (int j = 0; j < 3; j++) {
            double e = (AT(self->P, r, j) - AT(self->W, r, j)) * VAT(self->pos_keep, 3 * r + j);
            VAT(self->E, 3 * r + j) = e;
            e *= VAT(self->keep, 3 * r + j);
            acc += e * e;
        }
        VAT(self->norms, r) = sqrt(acc);
    }
    for (int b = 0; b < 2; b++) {
        double w[3] = {0.0, 0.0, 0.0};
        if (targets[b] != Py_None) {
            /* base: log(R* R_WB^T), R_WB^T given as Rt; swing: log(R* R_WSw^T) */
            double R[9];
            Mat A;
            Py_buffer bA;
            if (bind(targets[b], &A, &bA, 2, 3, 3, 0) < 0) return NULL;
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 3; j++) {
                    double acc = 0.0;
                    for (int m = 0; m < 3; m++)
                        acc += AT(A, i, m) * (b == 0 ? AT(self->Rt, m, j) : AT(self->Rsw, j, m));
                    R[3 * i + j] = acc;
                }
            PyBuffer_Release(&bA);
            log3(R, w);
        }
        int row = 3 * (npos + b);
        double acc = 0.0;
        for (int j = 0; j < 3; j++) {
            VAT(self->E, row + j) = w[j];
            double e = w[j] * VAT(self->keep, row + j);
            acc += e * e;
        }
        VAT(self->norms, npos + b) = sqrt(acc);
    }
    Py_RETURN_NONE;
}

static PyMethodDef error_methods[] = {
    {"run", (PyCFunction)error_run, METH_VARARGS,
     "run(R_base_target, R_swing_target): task errors and block norms (None: no target)."},
    {NULL, NULL, 0, NULL},
};

static PyTypeObject ErrorKernelType = {
    PyVarObject_HEAD_INIT(NULL, 0).tp_name = "qpgait.kinematics._kernels.ErrorKernel",
    .tp_basicsize = sizeof(ErrorKernel),
    .tp_dealloc = (destructor)error_dealloc,
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc = "ErrorKernel(P, W, R_WB^T, R_world_swing, E, pos_keep, keep, norms)",
    .tp_methods = error_methods,
    .tp_init = (initproc)error_init,
    .tp_new = PyType_GenericNew,
};

/* ------------------------------------------------------------------------------ StackKernel */

typedef struct {
    PyObject_HEAD
    Mat Xh, M, J, Jcom, S, coef[4];
    Py_buffer b_Xh, b_M, b_J, b_Jcom, b_S, b_coef[4];
    double com_scale;
    Py_ssize_t nv;
    int npos, bound;
} StackKernel;

static void stack_dealloc(StackKernel *self) {
    if (self->bound) {
        PyBuffer_Release(&self->b_Xh);
        PyBuffer_Release(&self->b_M);
        PyBuffer_Release(&self->b_J);
        PyBuffer_Release(&self->b_Jcom);
        PyBuffer_Release(&self->b_S);
        for (int i = 0; i < 4; i++) PyBuffer_Release(&self->b_coef[i]);
    }
    Py_TYPE(self)->tp_free((PyObject *)self);
}

static int stack_init(StackKernel *self, PyObject *args, PyObject *kw) {
    if (kw != NULL && PyDict_GET_SIZE(kw) != 0) {
        PyErr_SetString(PyExc_TypeError, "kernel: no keyword arguments");
        return -1;
    }
    PyObject *Xh, *M, *J, *Jcom, *S, *coef;
    double com_scale;
    if (self->bound) {
        PyErr_SetString(PyExc_RuntimeError, "kernel: already bound");
        return -1;
    }
    if (!PyArg_ParseTuple(args, "OOOOOOd", &Xh, &M, &J, &Jcom, &S, &coef, &com_scale)) return -1;
    if (!PyTuple_Check(coef) || PyTuple_GET_SIZE(coef) != 4) {
        PyErr_SetString(PyExc_ValueError, "kernel: coef must be a tuple of 4 arrays");
        return -1;
    }
    Py_buffer probe;
    if (PyObject_GetBuffer(Xh, &probe, PyBUF_STRIDES) < 0) return -1;
    Py_ssize_t npos = probe.ndim == 2 ? probe.shape[0] - 1 : -1;
    PyBuffer_Release(&probe);
    if (PyObject_GetBuffer(J, &probe, PyBUF_STRIDES) < 0) return -1;
    Py_ssize_t nv = probe.ndim == 2 ? probe.shape[1] : -1;
    PyBuffer_Release(&probe);
    if (npos < 1 || npos > MAXPTS + 1 || nv < 1) {
        PyErr_SetString(PyExc_ValueError, "kernel: Xh must be (npos + 1, 4), 1 <= npos <= 33, and J (6, nv)");
        return -1;
    }
    Py_ssize_t rows = 3 * (npos + 2);
    struct {
        PyObject *o;
        Mat *m;
        Py_buffer *b;
        Py_ssize_t r, c;
        int w;
    } spec[] = {
        {Xh, &self->Xh, &self->b_Xh, npos + 1, 4, 0},
        {M, &self->M, &self->b_M, 4, 3, 0},
        {J, &self->J, &self->b_J, 6, nv, 0},
        {Jcom, &self->Jcom, &self->b_Jcom, 3, nv, 0},
        {S, &self->S, &self->b_S, rows, nv, 1},
        {PyTuple_GET_ITEM(coef, 0), &self->coef[0], &self->b_coef[0], rows, nv, 0},
        {PyTuple_GET_ITEM(coef, 1), &self->coef[1], &self->b_coef[1], rows, nv, 0},
        {PyTuple_GET_ITEM(coef, 2), &self->coef[2], &self->b_coef[2], rows, nv, 0},
        {PyTuple_GET_ITEM(coef, 3), &self->coef[3], &self->b_coef[3], rows, nv, 0},
    };
    int nspec = (int)(sizeof(spec) / sizeof(spec[0]));
    for (int i = 0; i < nspec; i++) {
        if (bind(spec[i].o, spec[i].m, spec[i].b, 2, spec[i].r, spec[i].c, spec[i].w) < 0) {
            for (int j = 0; j < i; j++) PyBuffer_Release(spec[j].b);
            return -1;
        }
    }
    self->npos = (int)npos;
    self->nv = nv;
    self->com_scale = com_scale;
    self->bound = 1;
    return 0;
}

/* run(which): the stacked row blocks for coefficient set `which` (0..3). Per 3-row block, the
 * operator on a joint twist [v at the base origin; w] (base axes) rotated to the world: R_WB [I | -[x]x]
 * for the task points and the CoM (x in base coordinates), R_WB [0 | I] for the two orientations;
 * S = (Op J) * coef, then the CoM rows += s R_WB Jcom. */
static PyObject *stack_run(StackKernel *self, PyObject *arg) {
    long which = PyLong_AsLong(arg);
    if (which == -1 && PyErr_Occurred()) return NULL;
    if (!self->bound || which < 0 || which > 3) {
        PyErr_SetString(PyExc_ValueError, "kernel: run(which) takes 0..3");
        return NULL;
    }
    int npos = self->npos, nb = npos + 2;
    double R[3][3], Op[(MAXPTS + 4) * 3][6];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) R[i][j] = AT(self->M, j, i); /* M holds R_WB^T */
    for (int b = 0; b < nb; b++) {
        for (int i = 0; i < 3; i++) {
            double *row = Op[3 * b + i];
            if (b < npos) {
                double x0 = AT(self->Xh, 1 + b, 0), x1 = AT(self->Xh, 1 + b, 1), x2 = AT(self->Xh, 1 + b, 2);
                row[0] = R[i][0];
                row[1] = R[i][1];
                row[2] = R[i][2];
                row[3] = -(R[i][1] * x2 - R[i][2] * x1); /* -(R [x]x) */
                row[4] = -(R[i][2] * x0 - R[i][0] * x2);
                row[5] = -(R[i][0] * x1 - R[i][1] * x0);
            } else {
                row[0] = row[1] = row[2] = 0.0;
                row[3] = R[i][0];
                row[4] = R[i][1];
                row[5] = R[i][2];
            }
        }
    }
    const Mat *C = &self->coef[which];
    int com0 = 3 * (npos - 1);
    double s = self->com_scale;
    for (Py_ssize_t c = 0; c < self->nv; c++) {
        double j[6], jc[3];
        for (int k = 0; k < 6; k++) j[k] = AT(self->J, k, c);
        for (int k = 0; k < 3; k++) jc[k] = AT(self->Jcom, k, c);
        for (int r = 0; r < 3 * nb; r++) {
            const double *o = Op[r];
            double v = o[0] * j[0] + o[1] * j[1] + o[2] * j[2] + o[3] * j[3] + o[4] * j[4] + o[5] * j[5];
            v *= AT(*C, r, c);
            if (r >= com0 && r < com0 + 3) {
                int i = r - com0;
                v += s * (R[i][0] * jc[0] + R[i][1] * jc[1] + R[i][2] * jc[2]);
            }
            AT(self->S, r, c) = v;
        }
    }
    Py_RETURN_NONE;
}

static PyMethodDef stack_methods[] = {
    {"run", (PyCFunction)stack_run, METH_O, "run(which): the stacked Jacobian for coefficient set which (0..3)."},
    {NULL, NULL, 0, NULL},
};

static PyTypeObject StackKernelType = {
    PyVarObject_HEAD_INIT(NULL, 0).tp_name = "qpgait.kinematics._kernels.StackKernel",
    .tp_basicsize = sizeof(StackKernel),
    .tp_dealloc = (destructor)stack_dealloc,
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc = "StackKernel(Xh, M, J, Jcom, S, (coef x 4), com_scale)",
    .tp_methods = stack_methods,
    .tp_init = (initproc)stack_init,
    .tp_new = PyType_GenericNew,
};

static PyObject *py_log3(PyObject *mod, PyObject *arg) {
    Mat m;
    Py_buffer b;
    if (bind(arg, &m, &b, 2, 3, 3, 0) < 0) return NULL;
    double R[9], w[3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) R[3 * i + j] = AT(m, i, j);
    PyBuffer_Release(&b);
    log3(R, w);
    return Py_BuildValue("(ddd)", w[0], w[1], w[2]);
}

static PyMethodDef module_methods[] = {
    {"log3", py_log3, METH_O, "log3(R) -> (wx, wy, wz): the rotation vector of a 3x3 rotation (for tests)."},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef moduledef = {
    PyModuleDef_HEAD_INIT, "qpgait.kinematics._kernels", "qpgait's compiled knot-check kernels.", -1,
    module_methods,
};

PyMODINIT_FUNC PyInit__kernels(void) {
    if (PyType_Ready(&PoseKernelType) < 0 || PyType_Ready(&ErrorKernelType) < 0 ||
        PyType_Ready(&StackKernelType) < 0)
        return NULL;
    PyObject *m = PyModule_Create(&moduledef);
    if (m == NULL) return NULL;
    if (PyModule_AddIntConstant(m, "ABI", 2) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    Py_INCREF(&PoseKernelType);
    Py_INCREF(&ErrorKernelType);
    Py_INCREF(&StackKernelType);
    if (PyModule_AddObject(m, "PoseKernel", (PyObject *)&PoseKernelType) < 0 ||
        PyModule_AddObject(m, "ErrorKernel", (PyObject *)&ErrorKernelType) < 0 ||
        PyModule_AddObject(m, "StackKernel", (PyObject *)&StackKernelType) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
