// curvlib mesh viewer: a small, dependency-free WebGL viewer for one coloured
// triangle mesh. It respects the page around it: rotate by dragging with the
// mouse (or sideways with one finger: a vertical swipe scrolls the page,
// touch-action: pan-y), rotate and pinch-zoom with two fingers; the wheel
// zooms only with Ctrl/Cmd held (or a trackpad pinch) or after a click on the
// view, otherwise it scrolls the page; a hint on the view says so.
// Double-click to reset. Reads its data from the JSON in
// <script id="curvlib-data">: base64 float32 positions and normals, uint8
// colours, uint32 faces, a 3x3 initial rotation, and an optional colour bar.
(function () {
  "use strict";
  var data = JSON.parse(document.getElementById("curvlib-data").textContent);
  function decode(b64, Type) {
    var bin = atob(b64), bytes = new Uint8Array(bin.length);
    for (var i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
    return new Type(bytes.buffer);
  }
  var pos = decode(data.positions, Float32Array), nrm = decode(data.normals, Float32Array);
  var col = decode(data.colors, Uint8Array), idx = decode(data.faces, Uint32Array);
  var canvas = document.getElementById("view");
  var gl = canvas.getContext("webgl", {antialias: true, preserveDrawingBuffer: true});
  if (!gl) { document.body.insertAdjacentHTML("beforeend", "<p class='msg'>WebGL is not available in this browser.</p>"); return; }
  var bigIndex = pos.length / 3 > 65535;
  if (bigIndex && !gl.getExtension("OES_element_index_uint")) { document.body.insertAdjacentHTML("beforeend", "<p class='msg'>Mesh too large for this browser's WebGL.</p>"); return; }
  var vs = "attribute vec3 p; attribute vec3 n; attribute vec3 c; uniform mat4 mv; uniform mat4 pr;" +
    "varying vec3 vn; varying vec3 vc; varying vec3 vp;" +
    "void main(){ vec4 q = mv * vec4(p, 1.0); vp = q.xyz; vn = mat3(mv) * n; vc = c; gl_Position = pr * q; }";
  var fs = "precision mediump float; varying vec3 vn; varying vec3 vc; varying vec3 vp;" +
    "void main(){ vec3 N = normalize(vn); vec3 V = normalize(-vp); if (dot(N, V) < 0.0) N = -N;" +
    " vec3 L = normalize(vec3(0.3, 0.5, 1.0)); float d = max(dot(N, L), 0.0);" +
    " float s = pow(max(dot(reflect(-L, N), V), 0.0), 24.0);" +
    " gl_FragColor = vec4(vc * (0.35 + 0.65 * d) + 0.18 * s, 1.0); }";
  function shader(type, src) {
    var s = gl.createShader(type); gl.shaderSource(s, src); gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s));
    return s;
  }
  var prog = gl.createProgram();
  gl.attachShader(prog, shader(gl.VERTEX_SHADER, vs)); gl.attachShader(prog, shader(gl.FRAGMENT_SHADER, fs));
  gl.linkProgram(prog); gl.useProgram(prog);
  function attrib(name, array, size, type, normalized) {
    var b = gl.createBuffer(); gl.bindBuffer(gl.ARRAY_BUFFER, b); gl.bufferData(gl.ARRAY_BUFFER, array, gl.STATIC_DRAW);
    var loc = gl.getAttribLocation(prog, name); gl.enableVertexAttribArray(loc);
    gl.vertexAttribPointer(loc, size, type, normalized, 0, 0);
  }
  attrib("p", pos, 3, gl.FLOAT, false); attrib("n", nrm, 3, gl.FLOAT, false); attrib("c", col, 3, gl.UNSIGNED_BYTE, true);
  var ib = gl.createBuffer(); gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ib);
  var indexType = gl.UNSIGNED_INT;
  if (!bigIndex) { gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, new Uint16Array(idx), gl.STATIC_DRAW); indexType = gl.UNSIGNED_SHORT; }
  else gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, idx, gl.STATIC_DRAW);
  var uMV = gl.getUniformLocation(prog, "mv"), uPR = gl.getUniformLocation(prog, "pr");
  gl.enable(gl.DEPTH_TEST); gl.clearColor(1, 1, 1, 1);

  var R0 = data.rotation, R = R0.slice(), zoom = 1.0, center = data.center, radius = data.radius;
  function matmul3(a, b) {  // row-major 3x3
    var r = new Array(9);
    for (var i = 0; i < 3; i++) for (var j = 0; j < 3; j++) r[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
    return r;
  }
  function axisAngle(x, y, z, t) {
    var c = Math.cos(t), s = Math.sin(t), k = 1 - c;
    return [c + x * x * k, x * y * k - z * s, x * z * k + y * s, y * x * k + z * s, c + y * y * k, y * z * k - x * s,
            z * x * k - y * s, z * y * k + x * s, c + z * z * k];
  }
  function draw() {
    var w = canvas.clientWidth, h = canvas.clientHeight, dpr = window.devicePixelRatio || 1;
    if (w === 0 || h === 0) return;
    if (canvas.width !== Math.round(w * dpr) || canvas.height !== Math.round(h * dpr)) { canvas.width = Math.round(w * dpr); canvas.height = Math.round(h * dpr); }
    gl.viewport(0, 0, canvas.width, canvas.height);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    var fov = 30 * Math.PI / 180, aspect = w / h, dist = radius / Math.sin(fov / 2) / zoom * Math.max(1, 1 / aspect);
    var near = Math.max(dist - 2 * radius, dist * 0.01), far = dist + 2 * radius, f = 1 / Math.tan(fov / 2);
    var pr = [f / aspect, 0, 0, 0, 0, f, 0, 0, 0, 0, (far + near) / (near - far), -1, 0, 0, 2 * far * near / (near - far), 0];
    // model-view (column-major for WebGL): x' = R (x - center) - (0, 0, dist)
    var tx = -(R[0] * center[0] + R[1] * center[1] + R[2] * center[2]);
    var ty = -(R[3] * center[0] + R[4] * center[1] + R[5] * center[2]);
    var tz = -(R[6] * center[0] + R[7] * center[1] + R[8] * center[2]) - dist;
    var mv = [R[0], R[3], R[6], 0, R[1], R[4], R[7], 0, R[2], R[5], R[8], 0, tx, ty, tz, 1];
    gl.uniformMatrix4fv(uMV, false, new Float32Array(mv)); gl.uniformMatrix4fv(uPR, false, new Float32Array(pr));
    gl.drawElements(gl.TRIANGLES, idx.length, indexType, 0);
  }
  var pending = false;
  function redraw() { if (!pending) { pending = true; requestAnimationFrame(function () { pending = false; draw(); }); } }
  var last = null, pinch = null, active = false, downAt = null;
  var hint = document.createElement("div");
  hint.className = "hint";
  hint.setAttribute("aria-hidden", "true");
  document.body.appendChild(hint);
  var idle = "drag to rotate \u00b7 click, or hold Ctrl/\u2318, to zoom with the wheel";
  var hintTimer = null;
  function say(text, ms) {
    hint.textContent = text; hint.classList.add("show");
    clearTimeout(hintTimer);
    if (ms) hintTimer = setTimeout(function () { hint.textContent = active ? "wheel zooms \u00b7 click outside to release" : idle; hint.classList.toggle("show", active); }, ms);
  }
  hint.textContent = idle;
  function activate(on) {
    active = on; document.body.classList.toggle("active", on);
    say(on ? "wheel zooms \u00b7 click outside to release" : idle, on ? 0 : 1);
  }
  function rotateBy(dx, dy) {
    var len = Math.sqrt(dx * dx + dy * dy);
    if (len === 0) return;
    var t = len / Math.min(canvas.clientWidth, canvas.clientHeight) * Math.PI * 1.5;
    R = matmul3(axisAngle(dy / len, dx / len, 0, t), R); redraw();
  }
  // mouse and pen: drag rotates. A touch pointer only gets the sideways part of a swipe
  // (the browser keeps vertical swipes for scrolling the page, touch-action: pan-y).
  canvas.addEventListener("pointerdown", function (e) {
    last = [e.clientX, e.clientY]; downAt = [e.clientX, e.clientY];
    if (e.pointerType !== "touch") canvas.setPointerCapture(e.pointerId);
  });
  canvas.addEventListener("pointermove", function (e) {
    if (!last || pinch) return;
    if (e.pointerType === "touch") rotateBy(e.clientX - last[0], 0); else rotateBy(e.clientX - last[0], e.clientY - last[1]);
    last = [e.clientX, e.clientY];
  });
  canvas.addEventListener("pointerup", function (e) {
    if (downAt && e.pointerType !== "touch" && Math.hypot(e.clientX - downAt[0], e.clientY - downAt[1]) < 4) activate(true);
    last = null; downAt = null;
  });
  canvas.addEventListener("pointercancel", function () { last = null; downAt = null; });
  window.addEventListener("blur", function () { if (active) activate(false); });
  document.addEventListener("keydown", function (e) { if (e.key === "Escape" && active) activate(false); });
  canvas.addEventListener("wheel", function (e) {
    if (!(e.ctrlKey || e.metaKey || active)) { say("hold Ctrl/\u2318 (or click the view) to zoom with the wheel", 1500); return; }  // the page scrolls
    e.preventDefault(); zoom *= Math.exp(-e.deltaY * (e.ctrlKey && !active ? 0.01 : 0.001)); zoom = Math.min(Math.max(zoom, 0.2), 20); redraw();
  }, {passive: false});
  // two fingers: move together to rotate, pinch to zoom (one finger is left to the page)
  function two(e) {
    var a = e.touches[0], b = e.touches[1];
    return {d: Math.hypot(a.clientX - b.clientX, a.clientY - b.clientY), x: (a.clientX + b.clientX) / 2, y: (a.clientY + b.clientY) / 2};
  }
  canvas.addEventListener("touchstart", function (e) { if (e.touches.length === 2) { pinch = two(e); e.preventDefault(); } }, {passive: false});
  canvas.addEventListener("touchmove", function (e) {
    if (e.touches.length === 2 && pinch) {
      e.preventDefault();
      var now = two(e); zoom *= now.d / (pinch.d || now.d); zoom = Math.min(Math.max(zoom, 0.2), 20);
      rotateBy(now.x - pinch.x, now.y - pinch.y); pinch = now; redraw();
    }
  }, {passive: false});
  canvas.addEventListener("touchend", function (e) { if (e.touches.length < 2) pinch = null; }, {passive: true});
  canvas.addEventListener("dblclick", function () { R = R0.slice(); zoom = 1.0; redraw(); });
  window.addEventListener("resize", redraw);
  draw();
  document.body.setAttribute("data-ready", "1");
})();
