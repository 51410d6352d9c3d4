#!/usr/bin/env python3
"""ffgl: an independent fixed-function OpenGL renderer of cena's test scenes.

It draws a scene XML with the GL state a cena "look" names, on Mesa's
llvmpipe through EGL (no display), so that cena's WGSL emulation of
OpenGL 1.x lighting can be checked against GL itself. A look is global
ambient, normal rescaling and texture filters; what the file's elements
mean (a 2021 <color> is glColor under GL_COLOR_MATERIAL, its camera and
window) belongs to its dialect and is the same under every look. It shares no code
with cena: the two XML dialects are read here from their rules (see
docs/rendering.md, "The oracle"), for the subset the test scenes use.

    python3 tests/oracle/ffgl.py SCENE.xml --look 2021|course -o out.png \
        [--width W --height H] [--frames N]
    python3 tests/oracle/ffgl.py --probe      # can a GL context be made here?

Needs PyOpenGL (pip install PyOpenGL) and Mesa's libEGL/libGL. Exit codes:
0 done, 1 scene or file error, 3 no GL context (PyOpenGL or EGL missing).
"""

import argparse
import ctypes
import math
import os
import struct
import sys
import xml.etree.ElementTree as ET
import zlib

# EGL without a display server (Mesa's surfaceless platform, even where a
# DISPLAY is set) and Mesa's software rasteriser, llvmpipe: the tolerance
# of crates/cena/tests/oracle.rs is measured against it.
os.environ["PYOPENGL_PLATFORM"] = "egl"
os.environ["EGL_PLATFORM"] = "surfaceless"
os.environ.setdefault("LIBGL_ALWAYS_SOFTWARE", "1")
os.environ.setdefault("GALLIUM_DRIVER", "llvmpipe")

LOOKS = ("2021", "course")


class SceneError(Exception):
    pass


# ---------------------------------------------------------------- PNG files


def png_write(path, width, height, rgb_rows):
    """Writes 8-bit RGB rows (top first, each `bytes` of width*3)."""
    raw = b"".join(b"\x00" + row for row in rgb_rows)

    def chunk(kind, data):
        c = struct.pack(">I", len(data)) + kind + data
        return c + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    ihdr = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    data = (
        b"\x89PNG\r\n\x1a\n"
        + chunk(b"IHDR", ihdr)
        + chunk(b"IDAT", zlib.compress(raw, 6))
        + chunk(b"IEND", b"")
    )
    tmp = path + ".tmp"
    with open(tmp, "wb") as f:
        f.write(data)
    os.replace(tmp, path)


def png_read(path):
    """Reads an 8-bit, non-interlaced grey/RGB/grey-alpha/RGBA PNG.
    Returns (width, height, rows of RGBA bytes, top row first)."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise SceneError(f"{path}: not a PNG file")
    pos, idat, header = 8, [], None
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos : pos + 4])
        kind = data[pos + 4 : pos + 8]
        body = data[pos + 8 : pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
    if header is None:
        raise SceneError(f"{path}: no IHDR")
    width, height, depth, ctype, _, _, interlace = header
    channels = {0: 1, 2: 3, 4: 2, 6: 4}.get(ctype)
    if depth != 8 or channels is None or interlace:
        raise SceneError(f"{path}: only 8-bit non-interlaced grey/RGB(A) PNGs are read")
    raw = zlib.decompress(b"".join(idat))
    stride = width * channels
    rows, prev, p = [], bytearray(stride), 0
    for _ in range(height):
        ftype, line = raw[p], bytearray(raw[p + 1 : p + 1 + stride])
        p += 1 + stride
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = prev[i]
            c = prev[i - channels] if i >= channels else 0
            if ftype == 1:
                line[i] = (line[i] + a) & 255
            elif ftype == 2:
                line[i] = (line[i] + b) & 255
            elif ftype == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif ftype == 4:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + pred) & 255
        prev = line
        rgba = bytearray()
        for x in range(width):
            px = line[x * channels : (x + 1) * channels]
            if channels == 1:
                rgba += bytes((px[0], px[0], px[0], 255))
            elif channels == 2:
                rgba += bytes((px[0], px[0], px[0], px[1]))
            elif channels == 3:
                rgba += px + b"\xff"
            else:
                rgba += px
        rows.append(bytes(rgba))
    return width, height, rows


# ---------------------------------------------------------------- .3d models


def read_3d(path):
    """cena's native .3d: vertex count, strip count, N lines `x y z nx ny nz
    s t`, then one line of indices per triangle strip."""
    try:
        with open(path) as f:
            lines = [ln.split() for ln in f if ln.strip()]
    except OSError as e:
        raise SceneError(f"{path}: {e}") from e
    try:
        n, s = int(lines[0][0]), int(lines[1][0])
        verts = [[float(v) for v in ln] for ln in lines[2 : 2 + n]]
        strips = [[int(i) for i in ln] for ln in lines[2 + n : 2 + n + s]]
    except (IndexError, ValueError) as e:
        raise SceneError(f"{path}: not a native .3d file ({e})") from e
    if len(verts) != n or len(strips) != s or any(len(v) != 8 for v in verts):
        raise SceneError(f"{path}: counts do not fit the file")
    return verts, strips


# ---------------------------------------------------------------- matrices
# Column-major lists of 16 floats, as glLoadMatrixf takes them.


def perspective(fov_deg, aspect, near, far):
    f = 1.0 / math.tan(math.radians(fov_deg) / 2.0)
    m = [0.0] * 16
    m[0], m[5] = f / aspect, f
    m[10] = (far + near) / (near - far)
    m[11] = -1.0
    m[14] = 2.0 * far * near / (near - far)
    return m


def look_at(eye, centre, up):
    def sub(a, b):
        return [a[i] - b[i] for i in range(3)]

    def cross(a, b):
        return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]

    def norm(a):
        length = math.sqrt(sum(x * x for x in a))
        return [x / length for x in a]

    f = norm(sub(centre, eye))
    s = norm(cross(f, up))
    u = cross(s, f)
    m = [s[0], u[0], -f[0], 0.0, s[1], u[1], -f[1], 0.0, s[2], u[2], -f[2], 0.0, 0.0, 0.0, 0.0, 1.0]
    m[12] = -(s[0] * eye[0] + s[1] * eye[1] + s[2] * eye[2])
    m[13] = -(u[0] * eye[0] + u[1] * eye[1] + u[2] * eye[2])
    m[14] = f[0] * eye[0] + f[1] * eye[1] + f[2] * eye[2]
    return m


# ---------------------------------------------------------------- scene XML


def lower(el):
    """Element names and attribute names are case-insensitive: lower them."""
    el.tag = el.tag.lower()
    el.attrib = {k.lower(): v for k, v in el.attrib.items()}
    for c in el:
        lower(c)
    return el


def num(el, name, default):
    v = el.get(name)
    if v is None:
        return default
    try:
        return float(v)
    except ValueError as e:
        raise SceneError(f"<{el.tag} {name}={v!r}>: not a number") from e


def xyz(el, names=("x", "y", "z"), default=0.0):
    return [num(el, n, default) for n in names]


class Scene:
    """What the oracle draws: dialect, window, camera, lights, group tree."""

    def __init__(self, path):
        self.dir = os.path.dirname(os.path.abspath(path))
        try:
            root = lower(ET.parse(path).getroot())
        except (ET.ParseError, OSError) as e:
            raise SceneError(f"{path}: {e}") from e
        if root.tag not in ("world", "scene"):
            raise SceneError(f"{path}: root <{root.tag}> is neither <world> nor <scene>")
        self.dialect = root.tag
        self.root = root
        if self.dialect == "world":
            # cena's defaults for a <world> file without <window>/<camera>.
            self.window = (800, 600)
            self.camera = dict(eye=[0, 0, 10], centre=[0, 0, 0], up=[0, 1, 0], fov=60, near=1, far=1000)
        else:
            # The 2021 engine: 1366x768, orbit camera radius 150, beta 0.5 rad.
            r, beta, alpha = 150.0, 0.5, 0.0
            eye = [r * math.cos(beta) * math.sin(alpha), r * math.sin(beta), r * math.cos(beta) * math.cos(alpha)]
            self.window = (1366, 768)
            self.camera = dict(eye=eye, centre=[0, 0, 0], up=[0, 1, 0], fov=90, near=1, far=1000)
        for c in root:
            if c.tag == "window":
                self.window = (int(num(c, "width", 0)), int(num(c, "height", 0)))
            elif c.tag == "camera":
                self.read_camera(c)
        self.lights = []
        for ls in root.findall("lights"):
            for light in ls.findall("light"):
                self.lights.append(self.read_light(light))
        if len(self.lights) > 8:
            raise SceneError("more than 8 lights")
        self.groups = [g for g in root if g.tag == "group"]
        self.textures = {}
        self.meshes = {}

    def read_camera(self, c):
        for p in c:
            if p.tag == "position":
                self.camera["eye"] = xyz(p)
            elif p.tag == "lookat":
                self.camera["centre"] = xyz(p)
            elif p.tag == "up":
                self.camera["up"] = xyz(p)
            elif p.tag == "projection":
                for k in ("fov", "near", "far"):
                    self.camera[k] = num(p, k, self.camera[k])

    def read_light(self, el):
        """One light as GL parameters: position (w), spot, colours, attenuation."""
        ty = el.get("type", "").lower()
        light = dict(
            ambient=[0.0, 0.0, 0.0],
            diffuse=[1.0, 1.0, 1.0],
            specular=[1.0, 1.0, 1.0],
            spot_dir=[0.0, 0.0, -1.0],
            cutoff=180.0,
            exponent=0.0,
            att=[1.0, 0.0, 0.0],
        )
        if self.dialect == "world":
            if ty == "directional":
                light["position"] = xyz(el, ("dirx", "diry", "dirz")) + [0.0]
            else:
                light["position"] = xyz(el, ("posx", "posy", "posz")) + [1.0]
            if ty in ("spot", "spotlight"):
                light["spot_dir"] = xyz(el, ("dirx", "diry", "dirz"))
                light["cutoff"] = num(el, "cutoff", 180.0)
                light["exponent"] = num(el, "exponent", 0.0)
            for c in el:
                if c.tag in ("ambient", "diffuse", "specular"):
                    light[c.tag] = [v / 255.0 for v in xyz(c, ("r", "g", "b"))]
        else:
            w = 1.0 if ty in ("point", "spot", "spotlight") else 0.0
            light["position"] = xyz(el) + [w]
            light["spot_dir"] = xyz(el, ("spotdx", "spotdy", "spotdz"), None)
            light["spot_dir"] = [d if d is not None else dd for d, dd in zip(light["spot_dir"], [0, 0, -1])]
            light["cutoff"] = num(el, "spotcutoff", 180.0)
            light["exponent"] = num(el, "spotexp", 0.0)
            for key, prefix in (("ambient", "amb"), ("diffuse", "diff"), ("specular", "spec")):
                light[key] = xyz(el, (prefix + "r", prefix + "g", prefix + "b"), None)
                default = [0.0] * 3 if key == "ambient" else [1.0] * 3
                light[key] = [v if v is not None else d for v, d in zip(light[key], default)]
            light["att"] = xyz(el, ("attfx", "attfy", "attfz"), None)
            light["att"] = [v if v is not None else d for v, d in zip(light["att"], [1.0, 0.0, 0.0])]
        return light

    def path(self, name):
        return os.path.join(self.dir, name.replace("\\", "/"))


# ---------------------------------------------------------------- GL drawing


def gl_context(width, height):
    """A compatibility-profile GL context on EGL with an RGBA8 + depth FBO."""
    from OpenGL import EGL, GL

    dpy = EGL.eglGetDisplay(EGL.EGL_DEFAULT_DISPLAY)
    major, minor = EGL.EGLint(), EGL.EGLint()
    if not EGL.eglInitialize(dpy, ctypes.pointer(major), ctypes.pointer(minor)):
        raise RuntimeError("eglInitialize failed")
    attrs = [EGL.EGL_SURFACE_TYPE, EGL.EGL_PBUFFER_BIT, EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_BIT, EGL.EGL_NONE]
    config, count = EGL.EGLConfig(), EGL.EGLint()
    EGL.eglChooseConfig(dpy, (EGL.EGLint * len(attrs))(*attrs), ctypes.pointer(config), 1, ctypes.pointer(count))
    if count.value < 1:
        raise RuntimeError("no EGL config for desktop OpenGL")
    if not EGL.eglBindAPI(EGL.EGL_OPENGL_API):
        raise RuntimeError("eglBindAPI(EGL_OPENGL_API) failed")
    ctx = EGL.eglCreateContext(dpy, config, EGL.EGL_NO_CONTEXT, None)
    if not ctx or not EGL.eglMakeCurrent(dpy, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE, ctx):
        raise RuntimeError("no surfaceless GL context")
    fbo = GL.glGenFramebuffers(1)
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo)
    colour, depth = GL.glGenRenderbuffers(2)
    GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, colour)
    GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_RGBA8, width, height)
    GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0, GL.GL_RENDERBUFFER, colour)
    GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, depth)
    GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_DEPTH_COMPONENT24, width, height)
    GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_DEPTH_ATTACHMENT, GL.GL_RENDERBUFFER, depth)
    if GL.glCheckFramebufferStatus(GL.GL_FRAMEBUFFER) != GL.GL_FRAMEBUFFER_COMPLETE:
        raise RuntimeError("framebuffer incomplete")
    GL.glViewport(0, 0, width, height)
    return GL


def set_look(GL, look, dialect):
    """The GL state a look names (docs/rendering.md, "The oracle"): global
    ambient, normal rescaling (texture filters: see `texture`). How a file's
    colours reach GL is the dialect's, under every look: a <scene> file's
    engine had GL_COLOR_MATERIAL on and drew <color> as glColor; a <world>
    file's materials are glMaterial calls with GL_COLOR_MATERIAL off."""
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(GL.GL_LESS)
    GL.glEnable(GL.GL_CULL_FACE)
    GL.glCullFace(GL.GL_BACK)
    GL.glFrontFace(GL.GL_CCW)
    GL.glShadeModel(GL.GL_SMOOTH)
    GL.glLightModeli(GL.GL_LIGHT_MODEL_LOCAL_VIEWER, GL.GL_FALSE)
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, GL.GL_FALSE)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    GL.glClearColor(0.0, 0.0, 0.0, 1.0)
    if look == "2021":
        # GL's defaults: global ambient 0.2, no GL_NORMALIZE and no
        # GL_RESCALE_NORMAL (a model scaled by s is lit 1/s as brightly).
        GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0.2, 0.2, 0.2, 1.0))
        GL.glDisable(GL.GL_NORMALIZE)
        GL.glDisable(GL.GL_RESCALE_NORMAL)
    else:
        GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (1.0, 1.0, 1.0, 1.0))
        GL.glDisable(GL.GL_NORMALIZE)
        GL.glEnable(GL.GL_RESCALE_NORMAL)
    if dialect == "scene":
        # glColor sets ambient and diffuse (GL's default mode, made explicit).
        GL.glColorMaterial(GL.GL_FRONT_AND_BACK, GL.GL_AMBIENT_AND_DIFFUSE)
        GL.glEnable(GL.GL_COLOR_MATERIAL)
    else:
        GL.glDisable(GL.GL_COLOR_MATERIAL)
    GL.glColor3f(1.0, 1.0, 1.0)


def texture(GL, scene, look, name):
    key = scene.path(name)
    if key in scene.textures:
        return scene.textures[key]
    width, height, rows = png_read(key)
    pixels = b"".join(reversed(rows))  # GL's first row is t = 0, the image's bottom
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, GL.GL_REPEAT)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, GL.GL_REPEAT)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA8, width, height, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, pixels)
    if look == "2021":
        GL.glGenerateMipmap(GL.GL_TEXTURE_2D)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST_MIPMAP_LINEAR)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR)
    else:
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR)
    scene.textures[key] = tex
    return tex


def mesh(scene, name):
    """Interleaved T2F_N3F_V3F vertices and the strips' index arrays."""
    key = scene.path(name)
    if key not in scene.meshes:
        verts, strips = read_3d(key)
        flat = []
        for x, y, z, nx, ny, nz, s, t in verts:
            flat += (s, t, nx, ny, nz, x, y, z)
        data = (ctypes.c_float * len(flat))(*flat)
        index_arrays = [(ctypes.c_uint * len(st))(*st) for st in strips if len(st) >= 3]
        scene.meshes[key] = (data, index_arrays)
    return scene.meshes[key]


def draw_mesh(GL, scene, name):
    data, strips = mesh(scene, name)
    GL.glInterleavedArrays(GL.GL_T2F_N3F_V3F, 0, data)
    for idx in strips:
        GL.glDrawElements(GL.GL_TRIANGLE_STRIP, len(idx), GL.GL_UNSIGNED_INT, idx)


def material(GL, ambient, diffuse, specular, emission, shininess):
    face = GL.GL_FRONT_AND_BACK
    GL.glMaterialfv(face, GL.GL_AMBIENT, list(ambient) + [1.0])
    GL.glMaterialfv(face, GL.GL_DIFFUSE, list(diffuse) + [1.0])
    GL.glMaterialfv(face, GL.GL_SPECULAR, list(specular) + [1.0])
    GL.glMaterialfv(face, GL.GL_EMISSION, list(emission) + [1.0])
    GL.glMaterialf(face, GL.GL_SHININESS, min(max(shininess, 0.0), 128.0))


def model_2021(GL, scene, look, m):
    """A 2021 <model>: attributes 0-1, GL's defaults. Under COLOR_MATERIAL
    the ambient and diffuse given here are overridden by glColor."""

    def rgb(prefix, default):
        return [num(m, prefix + c, default) for c in "rgb"]

    material(GL, rgb("amb", 0.2), rgb("diff", 0.8), rgb("spec", 0.0), rgb("emiss", 0.0), num(m, "shine", 0.0))
    draw_textured(GL, scene, look, m.get("file"), m.get("texture"))


def model_world(GL, scene, look, m):
    """A <world> <model>: <color> children 0-255, course defaults."""
    mat = dict(diffuse=[200.0] * 3, ambient=[50.0] * 3, specular=[0.0] * 3, emissive=[0.0] * 3)
    shininess, tex = 0.0, None
    for c in m:
        if c.tag == "texture":
            tex = c.get("file")
        elif c.tag == "color":
            for p in c:
                if p.tag in mat:
                    mat[p.tag] = xyz(p, ("r", "g", "b"))
                elif p.tag == "shininess":
                    shininess = num(p, "value", 0.0)
    s = [[v / 255.0 for v in mat[k]] for k in ("ambient", "diffuse", "specular", "emissive")]
    material(GL, *s, shininess)
    draw_textured(GL, scene, look, m.get("file"), tex)


def draw_textured(GL, scene, look, file, tex):
    if file is None:
        raise SceneError("<model> without file")
    if tex:
        GL.glEnable(GL.GL_TEXTURE_2D)
        GL.glBindTexture(GL.GL_TEXTURE_2D, texture(GL, scene, look, tex))
    else:
        GL.glDisable(GL.GL_TEXTURE_2D)
    draw_mesh(GL, scene, file)
    GL.glDisable(GL.GL_TEXTURE_2D)


def transform(GL, t):
    if t.tag == "translate":
        GL.glTranslatef(*xyz(t))
    elif t.tag == "rotate":
        axis = ("axisx", "axisy", "axisz") if "axisx" in t.attrib else ("x", "y", "z")
        GL.glRotatef(num(t, "angle", 0.0), *xyz(t, axis))
    elif t.tag == "scale":
        GL.glScalef(*xyz(t))  # a missing factor is 0 in <scene> (the 2021 engine)


def group_2021(GL, scene, look, g):
    """A <scene> group: its transforms and <color> in document order, then
    its models, then its child groups. The matrix is pushed and popped; the
    colour is not (it is GL state and stays for all that is drawn after)."""
    GL.glPushMatrix()
    for c in g:
        if c.tag in ("translate", "rotate", "scale"):
            transform(GL, c)
        elif c.tag == "color":
            GL.glColor3f(*xyz(c, ("r", "g", "b")))
    for ms in g.findall("models"):
        for m in ms.findall("model"):
            model_2021(GL, scene, look, m)
    for c in g.findall("group"):
        group_2021(GL, scene, look, c)
    GL.glPopMatrix()


def group_world(GL, scene, look, g):
    GL.glPushMatrix()
    for tr in g.findall("transform"):
        for t in tr:
            if t.tag == "scale":
                GL.glScalef(*xyz(t, default=1.0))
            else:
                transform(GL, t)
    for ms in g.findall("models"):
        for m in ms.findall("model"):
            model_world(GL, scene, look, m)
    for c in g.findall("group"):
        group_world(GL, scene, look, c)
    GL.glPopMatrix()


def lights(GL, scene):
    """Every light set explicitly (GL_LIGHT1.. default to black otherwise),
    positions given after the view matrix, so they are fixed in the world."""
    for i, light in enumerate(scene.lights):
        n = GL.GL_LIGHT0 + i
        GL.glEnable(n)
        GL.glLightfv(n, GL.GL_AMBIENT, light["ambient"] + [1.0])
        GL.glLightfv(n, GL.GL_DIFFUSE, light["diffuse"] + [1.0])
        GL.glLightfv(n, GL.GL_SPECULAR, light["specular"] + [1.0])
        GL.glLightfv(n, GL.GL_POSITION, light["position"])
        GL.glLightfv(n, GL.GL_SPOT_DIRECTION, light["spot_dir"])
        GL.glLightf(n, GL.GL_SPOT_CUTOFF, light["cutoff"])
        GL.glLightf(n, GL.GL_SPOT_EXPONENT, light["exponent"])
        GL.glLightf(n, GL.GL_CONSTANT_ATTENUATION, light["att"][0])
        GL.glLightf(n, GL.GL_LINEAR_ATTENUATION, light["att"][1])
        GL.glLightf(n, GL.GL_QUADRATIC_ATTENUATION, light["att"][2])


class NoGL(Exception):
    pass


def render(scene, look, width, height, frames):
    try:
        GL = gl_context(width, height)
    except Exception as e:  # ImportError, EGL errors: all mean "no oracle here"
        raise NoGL(f"{type(e).__name__}: {e}") from e
    set_look(GL, look, scene.dialect)
    cam = scene.camera
    for _ in range(frames):
        # The current colour is not reset between frames: a 2021 scene's
        # last <color> is in force when the next frame starts.
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadMatrixf(perspective(cam["fov"], width / height, cam["near"], cam["far"]))
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadMatrixf(look_at(cam["eye"], cam["centre"], cam["up"]))
        lights(GL, scene)
        draw = group_world if scene.dialect == "world" else group_2021
        for g in scene.groups:
            draw(GL, scene, look, g)
    GL.glFinish()
    buf = (ctypes.c_ubyte * (width * height * 3))()
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    GL.glReadPixels(0, 0, width, height, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, buf)
    err = GL.glGetError()
    if err:
        raise RuntimeError(f"GL error {err:#x}")
    data = bytes(buf)
    stride = width * 3
    return [data[y * stride : (y + 1) * stride] for y in reversed(range(height))]


def probe():
    try:
        GL = gl_context(4, 4)
    except Exception as e:  # ImportError, EGL errors: all mean "no oracle here"
        print(f"no fixed-function GL here: {type(e).__name__}: {e}", file=sys.stderr)
        return 3
    print(GL.glGetString(GL.GL_RENDERER).decode(), "/", GL.glGetString(GL.GL_VERSION).decode())
    return 0


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scene", nargs="?")
    ap.add_argument("--look", choices=LOOKS, help="default: the dialect's (2021 for <scene>, course for <world>)")
    ap.add_argument("-o", "--output")
    ap.add_argument("--width", type=int)
    ap.add_argument("--height", type=int)
    ap.add_argument("--frames", type=int, default=3, help="frames drawn before the one read (steady state)")
    ap.add_argument("--probe", action="store_true", help="only check that a GL context can be made")
    a = ap.parse_args(argv)
    if a.probe:
        return probe()
    if not a.scene or not a.output:
        ap.error("SCENE and -o OUT.png are required")
    try:
        scene = Scene(a.scene)
        look = a.look or ("course" if scene.dialect == "world" else "2021")
        width = a.width or scene.window[0]
        height = a.height or scene.window[1]
        try:
            rows = render(scene, look, width, height, max(a.frames, 1))
        except NoGL as e:
            print(f"no fixed-function GL here: {e}", file=sys.stderr)
            return 3
        png_write(a.output, width, height, rows)
    except SceneError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
