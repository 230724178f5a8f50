// curvlib mesh viewer: a small, dependency-free WebGL viewer for one coloured
// triangle mesh. Rotate by dragging (mouse or one finger), zoom with the wheel
// (or two fingers), double-click to reset. Reads its data from the JSON in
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
  var last = null, pinch = null;
  function rotateBy(dx, dy) {
    var len = Math.sqrt(dx * dx + dy * dy);
    if (len === 0) return;
    var t = len / Math.min(canvas.clientWidth, canvas.clientHeight) * Math.PI * 1.5;
    R = matmul3(axisAngle(dy / len, dx / len, 0, t), R); redraw();
  }
  canvas.addEventListener("pointerdown", function (e) { last = [e.clientX, e.clientY]; canvas.setPointerCapture(e.pointerId); });
  canvas.addEventListener("pointermove", function (e) {
    if (!last || pinch) return; rotateBy(e.clientX - last[0], e.clientY - last[1]); last = [e.clientX, e.clientY];
  });
  canvas.addEventListener("pointerup", function () { last = null; });
  canvas.addEventListener("wheel", function (e) { e.preventDefault(); zoom *= Math.exp(-e.deltaY * 0.001); zoom = Math.min(Math.max(zoom, 0.2), 20); redraw(); }, {passive: false});
  canvas.addEventListener("touchstart", function (e) { if (e.touches.length === 2) pinch = Math.hypot(e.touches[0].clientX - e.touches[1].clientX, e.touches[0].clientY - e.touches[1].clientY); }, {passive: true});
  canvas.addEventListener("touchmove", function (e) {
    if (e.touches.length === 2 && pinch) { var d = Math.hypot(e.touches[0].clientX - e.touches[1].clientX, e.touches[0].clientY - e.touches[1].clientY); zoom *= d / pinch; pinch = d; redraw(); }
  }, {passive: true});
  canvas.addEventListener("touchend", function () { pinch = null; }, {passive: true});
  canvas.addEventListener("dblclick", function () { R = R0.slice(); zoom = 1.0; redraw(); });
  window.addEventListener("resize", redraw);
  draw();
  document.body.setAttribute("data-ready", "1");
})();
