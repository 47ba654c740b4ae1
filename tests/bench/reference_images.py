"""Exact reference images for the error-versus-time benchmark (numpy only).

Everything here is computed from the scene's geometry, independently of the
renderer:

- disk_rect_area: the exact area of a disk intersected with axis-aligned
  rectangles (closed form, vectorised).
- convex_rect_area: the exact area of a convex polygon intersected with
  axis-aligned rectangles (the rectangles clipped by the polygon's edges).
- sphere_rect_integral: the integral of a matte sphere's head-on radiance
  sqrt(1 - r^2 / R^2) over rectangles (exact in y, composite Gauss-Legendre in x).
- filtered: a pixel's value under a reconstruction filter, from an image given
  as exact subpixel-cell averages (the filter integrated by the midpoint rule
  over the cells; exact for a box filter whose edges fall on cell edges).
- filter_profile: the renderer's filters as the RenderMan spec defines them
  (core/render/filter.cpp), widths the full support in pixels.

Raster conventions (core/scene/camera.h): pixel (px, py) covers
[px, px + 1) x [py, py + 1) in raster units, its centre is (px + 0.5, py + 0.5),
raster y points down. The analytic scenes use a camera in which one world unit
is one pixel: raster x = X + W/2, raster y = H/2 - Y.
"""
import math

import numpy as np


# ---------------------------------------------------------------- disk

def _half_chord_integral(x, r):
    """Integral of sqrt(r^2 - t^2) dt from -r to x (x clamped to [-r, r])."""
    x = np.clip(x, -r, r)
    return 0.5 * (x * np.sqrt(np.maximum(r * r - x * x, 0.0)) + r * r * np.arcsin(x / r)) + 0.25 * math.pi * r * r


def _disk_cdf(x, y, r):
    """Area of the disk |p| < r with p.x < x and p.y < y.

    For a column at abscissa t the disk spans [-h, h], h = sqrt(r^2 - t^2),
    and the part below y has length clamp(y, -h, h) + h. Where h <= |y| that
    is 2h (y > 0) or 0 (y < 0); where h > |y| (|t| < a = sqrt(r^2 - y^2)) it
    is y + h. Both integrate in closed form.
    """
    x = np.asarray(x, dtype=np.float64)
    y = np.asarray(y, dtype=np.float64)
    x, y = np.broadcast_arrays(x, y)
    xc = np.clip(x, -r, r)
    a = np.sqrt(np.maximum(r * r - y * y, 0.0))  # 0 when |y| >= r
    H = lambda t: _half_chord_integral(t, r)
    # Outer parts |t| > a: 2h for y > 0, 0 for y < 0.
    left_hi = np.minimum(xc, -a)
    outer = 2.0 * (H(left_hi) - H(-r))
    outer += 2.0 * np.maximum(H(xc) - H(np.maximum(a, -r)), 0.0) * (xc > a)
    outer = np.where(y > 0, outer, 0.0)
    # Inner part |t| <= a: y + h.
    lo, hi = -a, np.minimum(xc, a)
    inner = np.where(hi > lo, y * (hi - lo) + H(hi) - H(lo), 0.0)
    inner = np.where(np.abs(y) < r, inner, 0.0)
    return outer + inner


def disk_rect_area(x0, x1, y0, y1, cx, cy, r):
    """Exact area of the disk (centre (cx, cy), radius r) inside [x0,x1] x [y0,y1]."""
    X0, X1, Y0, Y1 = (np.asarray(v, dtype=np.float64) for v in (x0 - cx, x1 - cx, y0 - cy, y1 - cy))
    return (_disk_cdf(X1, Y1, r) - _disk_cdf(X0, Y1, r) - _disk_cdf(X1, Y0, r) + _disk_cdf(X0, Y0, r))


# ---------------------------------------------------------------- convex polygons

def halfplanes(vertices):
    """The convex polygon (vertices in either winding) as rows (a, b, c): a x + b y <= c inside."""
    v = np.asarray(vertices, dtype=np.float64)
    n = len(v)
    signed = 0.5 * sum(v[i, 0] * v[(i + 1) % n, 1] - v[(i + 1) % n, 0] * v[i, 1] for i in range(n))
    if signed < 0:
        v = v[::-1]
    rows = []
    for i in range(n):
        p, q = v[i], v[(i + 1) % n]
        # Counter-clockwise: inside lies left of p->q, i.e. cross(q - p, x - p) >= 0.
        a, b = (q[1] - p[1]), -(q[0] - p[0])
        rows.append((a, b, a * p[0] + b * p[1]))
    return np.array(rows)


def _clip_batch(poly, count, plane):
    """Clip a batch of convex polygons (poly: N x M x 2, count: N) by one half-plane."""
    a, b, c = plane
    n, m, _ = poly.shape
    idx = np.arange(m)
    valid = idx[None, :] < count[:, None]
    nxt = np.where(idx[None, :] + 1 < count[:, None], idx[None, :] + 1, 0)
    cur_p = poly
    nxt_p = np.take_along_axis(poly, nxt[:, :, None].repeat(2, axis=2), axis=1)
    d_cur = a * cur_p[:, :, 0] + b * cur_p[:, :, 1] - c
    d_nxt = a * nxt_p[:, :, 0] + b * nxt_p[:, :, 1] - c
    in_cur, in_nxt = d_cur <= 0, d_nxt <= 0
    t = np.where(d_cur != d_nxt, d_cur / np.where(d_cur != d_nxt, d_cur - d_nxt, 1.0), 0.0)
    cross = cur_p + t[:, :, None] * (nxt_p - cur_p)
    # Each edge emits up to two vertices: its start if inside, the crossing if it crosses.
    out = np.stack([cur_p, cross], axis=2).reshape(n, 2 * m, 2)
    keep = np.stack([valid & in_cur, valid & (in_cur != in_nxt)], axis=2).reshape(n, 2 * m)
    order = np.argsort(~keep, axis=1, kind="stable")
    out = np.take_along_axis(out, order[:, :, None].repeat(2, axis=2), axis=1)
    return out, keep.sum(axis=1)


def _shoelace(poly, count):
    m = poly.shape[1]
    idx = np.arange(m)
    nxt = np.where(idx[None, :] + 1 < count[:, None], idx[None, :] + 1, 0)
    nxt_p = np.take_along_axis(poly, nxt[:, :, None].repeat(2, axis=2), axis=1)
    term = poly[:, :, 0] * nxt_p[:, :, 1] - nxt_p[:, :, 0] * poly[:, :, 1]
    term = np.where(idx[None, :] < count[:, None], term, 0.0)
    return 0.5 * np.abs(term.sum(axis=1))


def convex_rect_area(x0, x1, y0, y1, planes):
    """Exact area of the convex region {a x + b y <= c for every plane} inside each rectangle.

    Rectangles wholly inside or wholly outside one plane are settled from their
    corners; only those a boundary crosses are clipped.
    """
    x0, x1, y0, y1 = np.broadcast_arrays(*(np.asarray(v, dtype=np.float64) for v in (x0, x1, y0, y1)))
    shape = x0.shape
    x0, x1, y0, y1 = x0.ravel(), x1.ravel(), y0.ravel(), y1.ravel()
    corners = np.stack([np.stack([x0, y0], 1), np.stack([x1, y0], 1), np.stack([x1, y1], 1),
                        np.stack([x0, y1], 1)], axis=1)  # N x 4 x 2
    inside_all = np.ones(len(x0), bool)
    outside_any = np.zeros(len(x0), bool)
    for a, b, c in planes:
        d = a * corners[:, :, 0] + b * corners[:, :, 1] - c
        inside_all &= (d <= 0).all(axis=1)
        outside_any |= (d >= 0).all(axis=1)
    area = np.where(inside_all, (x1 - x0) * (y1 - y0), 0.0)
    todo = np.nonzero(~inside_all & ~outside_any)[0]
    if len(todo):
        m = 4 + len(planes)
        poly = np.zeros((len(todo), m, 2))
        poly[:, :4] = corners[todo]
        count = np.full(len(todo), 4)
        for plane in planes:
            poly, count = _clip_batch(poly, count, plane)
            poly = poly[:, :m]
        area[todo] = _shoelace(poly, count)
    return area.reshape(shape)


# ---------------------------------------------------------------- matte sphere

def sphere_rect_integral(x0, x1, y0, y1, cx, cy, R, nodes=8, panels=8):
    """Integral of sqrt(1 - ((x-cx)^2 + (y-cy)^2) / R^2) over each rectangle, 0 outside the disk.

    Exact in y (the antiderivative of sqrt(c^2 - t^2)); in x composite
    Gauss-Legendre (panels x nodes points per rectangle). The x integrand is
    smooth except for (.)^(3/2) kinks where the chord end meets y0 or y1, which
    this resolves to far below the renderer's errors; --self-test measures it.
    """
    x0, x1, y0, y1 = np.broadcast_arrays(*(np.asarray(v, dtype=np.float64) for v in (x0, x1, y0, y1)))
    g, w = np.polynomial.legendre.leggauss(nodes)
    total = np.zeros(x0.shape)
    width = (x1 - x0) / panels
    for k in range(panels):
        a = x0 + k * width
        for gi, wi in zip(g, w):
            x = a + (gi + 1) * 0.5 * width - cx
            c = np.sqrt(np.maximum(R * R - x * x, 0.0))
            lo = np.clip(y0 - cy, -c, c)
            hi = np.clip(y1 - cy, -c, c)
            F = lambda t: 0.5 * (t * np.sqrt(np.maximum(c * c - t * t, 0.0)) +
                                 c * c * np.arcsin(np.where(c > 0, t / np.where(c > 0, c, 1.0), 0.0)))
            total += wi * 0.5 * width * (F(hi) - F(lo)) / R
    return total


# ---------------------------------------------------------------- filters

def _catmull_rom(x):
    x = np.abs(x)
    return np.where(x < 1, 1.5 * x ** 3 - 2.5 * x ** 2 + 1,
                    np.where(x < 2, -0.5 * x ** 3 + 2.5 * x ** 2 - 4 * x + 2, 0.0))


def _mitchell(x, B=1.0 / 3, C=1.0 / 3):
    x = np.abs(x)
    near = ((12 - 9 * B - 6 * C) * x ** 3 + (-18 + 12 * B + 6 * C) * x ** 2 + (6 - 2 * B)) / 6
    far = ((-B - 6 * C) * x ** 3 + (6 * B + 30 * C) * x ** 2 + (-12 * B - 48 * C) * x + (8 * B + 24 * C)) / 6
    return np.where(x < 1, near, np.where(x < 2, far, 0.0))


def filter_profile(name, x, width):
    """The 1-D profile of a separable RenderMan filter of full width `width` at offset x."""
    x = np.asarray(x, dtype=np.float64)
    r = 0.5 * width
    inside = np.abs(x) < r
    if name == "box":
        v = np.ones_like(x)
    elif name == "triangle":
        v = 1 - np.abs(x) / r
    elif name == "gaussian":
        v = np.exp(-2 * (2 * x / width) ** 2)
    elif name == "separable-catmull-rom":
        v = _catmull_rom(x * 4 / width)
    elif name == "mitchell":
        v = _mitchell(x * 4 / width)
    elif name == "sinc":
        px = math.pi * np.where(x == 0, 1.0, x)
        v = np.where(x == 0, 1.0, np.cos(0.5 * math.pi * x / r) * np.sin(px) / px)
    else:
        raise ValueError("not a separable filter: " + name)
    return np.where(inside, v, 0.0)


def filter_2d(name, dx, dy, xwidth, ywidth):
    """The filter's weight at offset (dx, dy) from the pixel centre."""
    if name == "catmull-rom":  # the spec's radial catmull-rom, r in [0, 2] over the support
        r2 = (dx / (0.5 * xwidth)) ** 2 + (dy / (0.5 * ywidth)) ** 2
        return np.where(r2 < 1, _catmull_rom(2 * np.sqrt(np.minimum(r2, 1.0))), 0.0)
    return filter_profile(name, dx, xwidth) * filter_profile(name, dy, ywidth)


def filtered(cells, s, name, xwidth, ywidth, margin):
    """Pixel values under a filter, from exact cell averages.

    cells: (Hc, Wc[, C]) averages over cells of 1/s pixel, covering the image
    grown by `margin` pixels on every side. Returns (H, W[, C]) with
    H = Hc / s - 2 margin: pixel p = sum F(cell centre - p's centre) cell / sum F.
    """
    hc, wc = cells.shape[:2]
    h, w = hc // s - 2 * margin, wc // s - 2 * margin
    rx, ry = 0.5 * xwidth, 0.5 * ywidth
    if rx > margin + 0.5 or ry > margin + 0.5:
        raise ValueError("margin too small for the filter")
    kx = int(math.ceil(rx * s))
    ky = int(math.ceil(ry * s))
    # Offsets of cell centres from a pixel centre, which lies on a cell corner.
    ox = (np.arange(-kx, kx) + 0.5) / s
    oy = (np.arange(-ky, ky) + 0.5) / s
    kernel = filter_2d(name, ox[None, :], oy[:, None], xwidth, ywidth)
    out = np.zeros((h, w) + cells.shape[2:])
    for j in range(2 * ky):
        for i in range(2 * kx):
            if kernel[j, i] == 0:
                continue
            # The cell at offset (i - kx, j - ky) from pixel (px, py)'s centre corner.
            r0 = (margin * s) + s // 2 - ky + j
            c0 = (margin * s) + s // 2 - kx + i
            out += kernel[j, i] * cells[r0:r0 + h * s:s, c0:c0 + w * s:s]
    return out / kernel.sum()


# ---------------------------------------------------------------- metrics

def rmse(a, b):
    return float(np.sqrt(np.mean((np.asarray(a, np.float64) - np.asarray(b, np.float64)) ** 2)))


def psnr(a, b, peak=1.0):
    e = rmse(a, b)
    return float("inf") if e == 0 else 20 * math.log10(peak / e)


def max_abs(a, b):
    return float(np.max(np.abs(np.asarray(a, np.float64) - np.asarray(b, np.float64))))
