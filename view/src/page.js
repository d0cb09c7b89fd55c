// The cdts 3-D page. A scene whose arms are robots with meshes (view.robots, scene.arms, each
// frame's joint values q) is drawn by three.js with a depth buffer; any other scene, and every
// scene when the browser has no WebGL (or the address says ?renderer=canvas), by this file's own
// canvas painter: capsules along the links, painted far to near. Both share the camera (drag
// orbits, shift-drag pans, the wheel zooms), the ground grid with its scale, the world axes and
// the legend; the slider and play step through frames. ?scene=N&frame=M opens scene N at frame M.
(function () {
  "use strict";
  var view = JSON.parse(document.getElementById("view-data").textContent);
  var flat = document.getElementById("view");
  var gl = document.getElementById("gl");
  var ctx = flat.getContext("2d");
  var select = document.getElementById("scene");
  var slider = document.getElementById("frame");
  var button = document.getElementById("play");
  var label = document.getElementById("at");
  var markerBar = document.getElementById("markers");
  var legend = document.getElementById("legend");
  var axisLabels = ["x", "y", "z"].map(function (name) { return document.getElementById("axis-" + name); });
  var params = new URLSearchParams(window.location.search);
  var ARM_COLORS = ["#3a6fd8", "#e07b39", "#2ca02c", "#9467bd", "#8c564b", "#7f7f7f"];
  var AXIS_COLORS = ["#d62728", "#2ca02c", "#1f5fd6"];
  var BACKGROUND = "#f7f7f5";
  var LINK_RADIUS = 0.04, AXIS_LENGTH = 0.3, GRID_CELL = 0.1;
  var state = { scene: 0, frame: 0, playing: false, clock: 0 };
  var cam = { yaw: -2.2, pitch: 0.42, dist: 3, target: [0, 0, 0.4], fov: 0.8 };
  var grid = { center: [0, 0], half: 1 };

  function sub(a, b) { return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]; }
  function add(a, b) { return [a[0] + b[0], a[1] + b[1], a[2] + b[2]]; }
  function scale(a, s) { return [a[0] * s, a[1] * s, a[2] * s]; }
  function dot(a, b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
  function cross(a, b) { return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]; }
  function unit(a) { var l = Math.sqrt(dot(a, a)) || 1; return scale(a, 1 / l); }

  // Poses: {p: translation, q: [w, x, y, z]}; compose(a, b) applies b first, then a.
  function qmul(a, b) {
    return [a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3], a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
      a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1], a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]];
  }
  function rotate(q, v) {
    var r = qmul(qmul(q, [0, v[0], v[1], v[2]]), [q[0], -q[1], -q[2], -q[3]]);
    return [r[1], r[2], r[3]];
  }
  function compose(a, b) { return { p: add(rotate(a.q, b.p), a.p), q: qmul(a.q, b.q) }; }
  function pose(array) { return { p: array.slice(0, 3), q: array.slice(3, 7) }; }
  function motion(joint, value) {
    var a = joint.axis;
    if (joint.prismatic) { return { p: scale(a, value), q: [1, 0, 0, 0] }; }
    var s = Math.sin(0.5 * value);
    return { p: [0, 0, 0], q: [Math.cos(0.5 * value), s * a[0], s * a[1], s * a[2]] };
  }

  // Each body's world pose for arm `arm` of the scene at joint values q: the base first, then
  // the frame of every moving joint (the Rust model's bodies, fixed links merged).
  function bodyPoses(arm, q) {
    var robot = view.robots[arm.robot], at = pose(arm.base), out = [at];
    robot.joints.forEach(function (joint, k) {
      at = compose(compose(at, pose(joint.placement)), motion(joint, q[k]));
      out.push(at);
    });
    return out;
  }

  function scenes() { return view.scenes || []; }
  function current() { return scenes()[state.scene] || { frames: [], shapes: [], markers: [] }; }
  function frameOf(s) { return (s.frames || [])[state.frame]; }
  function hasRobots(s) {
    return (s.arms || []).length > 0 && (view.robots || []).length > 0 && (s.frames || []).every(function (f) {
      return (f.q || []).length === s.arms.length;
    });
  }

  // The camera looks at the bounding box of every arm point and shape of the scene; the grid
  // covers it, in whole cells.
  function fit() {
    var lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    function grow(p) { for (var i = 0; i < 3; i++) { lo[i] = Math.min(lo[i], p[i]); hi[i] = Math.max(hi[i], p[i]); } }
    var s = current();
    (s.frames || []).forEach(function (f) {
      (f.arms || []).forEach(function (a) { a.forEach(grow); });
      (f.shapes || []).forEach(function (sh) { (sh.points || []).forEach(grow); });
    });
    (s.shapes || []).forEach(function (sh) { (sh.points || []).forEach(grow); });
    if (lo[0] === Infinity) { lo = [-0.5, -0.5, 0]; hi = [0.5, 0.5, 1]; }
    cam.target = scale(add(lo, hi), 0.5);
    cam.dist = Math.max(1.2, 1.3 * Math.sqrt(dot(sub(hi, lo), sub(hi, lo))));
    var half = Math.max(hi[0] - lo[0], hi[1] - lo[1]) * 0.5 + 0.4;
    grid.half = Math.ceil(half / GRID_CELL) * GRID_CELL;
    grid.center = [0, 1].map(function (i) { return Math.round(cam.target[i] / GRID_CELL) * GRID_CELL; });
  }

  function camera() {
    var cy = Math.cos(cam.yaw), sy = Math.sin(cam.yaw), cp = Math.cos(cam.pitch), sp = Math.sin(cam.pitch);
    var forward = [-cp * cy, -cp * sy, -sp];
    var right = unit(cross(forward, [0, 0, 1]));
    return { eye: sub(cam.target, scale(forward, cam.dist)), forward: forward, right: right, up: cross(right, forward) };
  }

  // World point to canvas pixels (CSS pixels times `ratio`), or null behind the camera.
  function projector(w, h) {
    var c = camera(), f = 0.5 * h / Math.tan(0.5 * cam.fov);
    return function (p) {
      var d = sub(p, c.eye), z = dot(d, c.forward);
      if (z < 0.05) { return null; }
      var s = f / z;
      return { x: 0.5 * w + dot(d, c.right) * s, y: 0.5 * h - dot(d, c.up) * s, z: z, s: s };
    };
  }

  function rgb(color) {
    var m = /^#([0-9a-f]{6})$/i.exec(color || "");
    if (!m) { return null; }
    var n = parseInt(m[1], 16);
    return [(n >> 16) & 255, (n >> 8) & 255, n & 255];
  }

  // A colour darkened with distance, for depth.
  function shade(color, z) {
    var k = Math.max(0.55, Math.min(1, 1.25 - 0.12 * z)), c = rgb(color);
    return c ? "rgb(" + c.map(function (x) { return Math.round(x * k); }).join(",") + ")" : color;
  }

  function alpha(color, a) {
    var c = rgb(color);
    return c ? "rgba(" + c.join(",") + "," + a + ")" : color;
  }

  // ---- The canvas painter ----------------------------------------------------------------

  function path(points, close) {
    ctx.beginPath();
    points.forEach(function (p, i) { if (i === 0) { ctx.moveTo(p.x, p.y); } else { ctx.lineTo(p.x, p.y); } });
    if (close) { ctx.closePath(); }
  }

  function armItems(project, f, out) {
    (f.arms || []).forEach(function (arm, i) {
      var color = ARM_COLORS[i % ARM_COLORS.length];
      var base = project(arm[0]);
      if (base) {
        out.push({ z: base.z + 0.01, draw: function () {
          ctx.fillStyle = shade("#555555", base.z);
          ctx.beginPath(); ctx.arc(base.x, base.y, Math.max(3, 0.09 * base.s), 0, 2 * Math.PI); ctx.fill();
        } });
      }
      for (var k = 0; k + 1 < arm.length; k++) {
        (function (a, b) {
          var pa = project(a), pb = project(b);
          if (!pa || !pb) { return; }
          var z = 0.5 * (pa.z + pb.z);
          out.push({ z: z, draw: function () {
            ctx.lineCap = "round";
            ctx.strokeStyle = shade(color, z);
            ctx.lineWidth = Math.max(2, 2 * LINK_RADIUS * 0.5 * (pa.s + pb.s));
            path([pa, pb], false); ctx.stroke();
            ctx.strokeStyle = "rgba(255,255,255,0.35)";
            ctx.lineWidth *= 0.3;
            path([pa, pb], false); ctx.stroke();
          } });
        })(arm[k], arm[k + 1]);
      }
    });
  }

  function drawShape(sh, q) {
    var color = sh.color || "#d62728";
    ctx.lineCap = "round";
    ctx.lineWidth = 2;
    ctx.strokeStyle = color;
    ctx.fillStyle = color;
    if (sh.kind === "point") {
      ctx.beginPath(); ctx.arc(q[0].x, q[0].y, Math.max(3, 0.015 * q[0].s), 0, 2 * Math.PI); ctx.fill();
    } else if (sh.kind === "sphere") {
      var r = sh.radius * q[0].s;
      var g = ctx.createRadialGradient(q[0].x - 0.3 * r, q[0].y - 0.3 * r, 0.1 * r, q[0].x, q[0].y, r);
      g.addColorStop(0, alpha(color, 0.28)); g.addColorStop(1, alpha(color, 0.08));
      ctx.fillStyle = g;
      ctx.beginPath(); ctx.arc(q[0].x, q[0].y, r, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
    } else if (sh.kind === "polygon") {
      path(q, true);
      if (sh.filled) { ctx.fillStyle = alpha(color, 0.22); ctx.fill(); }
      ctx.stroke();
    } else if (sh.kind === "arrow" && q.length === 2) {
      ctx.lineWidth = 3;
      path(q, false); ctx.stroke();
      var dx = q[1].x - q[0].x, dy = q[1].y - q[0].y, l = Math.sqrt(dx * dx + dy * dy) || 1;
      var ux = dx / l, uy = dy / l;
      ctx.beginPath();
      ctx.moveTo(q[1].x, q[1].y);
      ctx.lineTo(q[1].x - 12 * ux + 6 * uy, q[1].y - 12 * uy - 6 * ux);
      ctx.lineTo(q[1].x - 12 * ux - 6 * uy, q[1].y - 12 * uy + 6 * ux);
      ctx.closePath(); ctx.fill();
    } else {
      path(q, false); ctx.stroke();
    }
  }

  function items(project) {
    var out = [], s = current(), f = frameOf(s);
    if (f) { armItems(project, f, out); }
    (s.shapes || []).concat(f ? f.shapes || [] : []).forEach(function (sh) {
      var q = (sh.points || []).map(project);
      if (q.length === 0 || q.some(function (p) { return p === null; })) { return; }
      var z = q.reduce(function (m, p) { return m + p.z; }, 0) / q.length;
      out.push({ z: z, draw: function () { drawShape(sh, q); } });
    });
    return out;
  }

  function line(project, a, b) {
    var pa = project(a), pb = project(b);
    if (pa && pb) { ctx.beginPath(); ctx.moveTo(pa.x, pa.y); ctx.lineTo(pb.x, pb.y); ctx.stroke(); }
  }

  function groundAndAxes(project) {
    ctx.strokeStyle = "#dcdcd6";
    ctx.lineWidth = 1;
    var c = grid.center, h = grid.half;
    for (var v = -h; v <= h + 1e-9; v += GRID_CELL) {
      line(project, [c[0] - h, c[1] + v, 0], [c[0] + h, c[1] + v, 0]);
      line(project, [c[0] + v, c[1] - h, 0], [c[0] + v, c[1] + h, 0]);
    }
    ctx.lineWidth = 3;
    AXIS_COLORS.forEach(function (color, i) {
      var tip = [0, 0, 0]; tip[i] = AXIS_LENGTH;
      ctx.strokeStyle = color;
      line(project, [0, 0, 0], tip);
    });
  }

  function paintFlat(w, h) {
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = BACKGROUND;
    ctx.fillRect(0, 0, w, h);
    var project = projector(w, h);
    groundAndAxes(project);
    items(project).sort(function (a, b) { return b.z - a.z; }).forEach(function (it) { it.draw(); });
  }

  // ---- The WebGL drawing (three.js) ------------------------------------------------------

  var webgl = null;

  function startWebgl() {
    if (params.get("renderer") === "canvas" || typeof THREE === "undefined" || !(view.robots || []).length) { return null; }
    try {
      var renderer = new THREE.WebGLRenderer({ canvas: gl, antialias: true, preserveDrawingBuffer: true });
      renderer.setClearColor(new THREE.Color(BACKGROUND));
      var geometries = {};
      (view.meshes || []).forEach(function (m) {
        var g = new THREE.BufferGeometry();
        g.setAttribute("position", new THREE.Float32BufferAttribute(m.positions.map(function (x) { return x * 1e-4; }), 3));
        g.setIndex(m.triangles);
        g.computeVertexNormals();
        geometries[m.name] = g;
      });
      var world = new THREE.Scene();
      world.add(new THREE.AmbientLight(0xffffff, 0.55));
      var sun = new THREE.DirectionalLight(0xffffff, 2.6);
      sun.position.set(2, -3, 4);
      world.add(sun);
      var fill = new THREE.DirectionalLight(0xffffff, 0.9);
      fill.position.set(-3, 2, 1);
      world.add(fill);
      var camera3 = new THREE.PerspectiveCamera(cam.fov * 180 / Math.PI, 1, 0.02, 200);
      camera3.up.set(0, 0, 1);
      return { renderer: renderer, geometries: geometries, world: world, camera: camera3, scene: null, arms: [],
        shapes: new THREE.Group(), unit: { cylinder: new THREE.CylinderGeometry(1, 1, 1, 12),
          cone: new THREE.ConeGeometry(1, 1, 16), sphere: new THREE.SphereGeometry(1, 24, 16) } };
    } catch (e) {
      return null;
    }
  }

  // One material per colour and opacity, made once: shapes are rebuilt every frame, and a new
  // material each time would pile up in the renderer while the page plays.
  var materials = {};
  function material(color, opacity) {
    var key = (color || "#d62728") + "/" + opacity;
    if (materials[key]) { return materials[key]; }
    var m = new THREE.MeshLambertMaterial({ color: new THREE.Color(color || "#d62728") });
    if (opacity < 1) { m.transparent = true; m.opacity = opacity; m.depthWrite = false; m.side = THREE.DoubleSide; }
    materials[key] = m;
    return m;
  }

  // The scene's static objects: the grid, the axes, one group per body of every arm.
  function buildWebglScene() {
    var w = webgl, s = current();
    if (w.scene) { w.world.remove(w.scene); }
    w.scene = new THREE.Group();
    var cells = Math.round(2 * grid.half / GRID_CELL);
    var ground = new THREE.GridHelper(2 * grid.half, cells, 0xc8c8c0, 0xdcdcd6);
    ground.rotation.x = Math.PI / 2;
    ground.position.set(grid.center[0], grid.center[1], 0);
    w.scene.add(ground);
    AXIS_COLORS.forEach(function (color, i) {
      var tip = [0, 0, 0]; tip[i] = AXIS_LENGTH;
      w.scene.add(rod([0, 0, 0], tip, 0.006, material(color, 1)));
    });
    w.arms = (s.arms || []).map(function (arm, i) {
      var robot = view.robots[arm.robot], look = material(ARM_COLORS[i % ARM_COLORS.length], 1);
      var bodies = [];
      for (var k = 0; k <= robot.joints.length; k++) { bodies.push(new THREE.Group()); w.scene.add(bodies[k]); }
      robot.parts.forEach(function (part) {
        if (!Object.prototype.hasOwnProperty.call(w.geometries, part.mesh)) { return; }
        var mesh = new THREE.Mesh(w.geometries[part.mesh], look), at = pose(part.placement);
        mesh.scale.set(part.scale[0], part.scale[1], part.scale[2]);
        mesh.position.set(at.p[0], at.p[1], at.p[2]);
        mesh.quaternion.set(at.q[1], at.q[2], at.q[3], at.q[0]);
        bodies[part.joint === null || part.joint === undefined ? 0 : part.joint + 1].add(mesh);
      });
      return bodies;
    });
    w.scene.add(w.shapes);
    w.world.add(w.scene);
  }

  // A cylinder of `radius` from a to b.
  function rod(a, b, radius, look) {
    var d = sub(b, a), l = Math.sqrt(dot(d, d)) || 1e-9, m = new THREE.Mesh(webgl.unit.cylinder, look);
    var mid = add(a, scale(d, 0.5));
    m.position.set(mid[0], mid[1], mid[2]);
    m.scale.set(radius, l, radius);
    m.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), new THREE.Vector3(d[0] / l, d[1] / l, d[2] / l));
    return m;
  }

  function webglShape(sh) {
    var p = sh.points || [], look = material(sh.color, 1), group = new THREE.Group();
    if (sh.kind === "point") {
      var dot3 = new THREE.Mesh(webgl.unit.sphere, look);
      dot3.position.set(p[0][0], p[0][1], p[0][2]);
      dot3.scale.setScalar(0.015);
      group.add(dot3);
    } else if (sh.kind === "sphere") {
      var ball = new THREE.Mesh(webgl.unit.sphere, material(sh.color, 0.18));
      ball.position.set(p[0][0], p[0][1], p[0][2]);
      ball.scale.setScalar(sh.radius);
      group.add(ball);
    } else if (sh.kind === "arrow") {
      var d = sub(p[1], p[0]), l = Math.sqrt(dot(d, d)) || 1e-9, head = Math.min(0.05, 0.4 * l);
      var neck = sub(p[1], scale(d, head / l));
      group.add(rod(p[0], neck, 0.006, look));
      var cone = rod(neck, p[1], 0.02, look);
      cone.geometry = webgl.unit.cone;
      group.add(cone);
    } else {
      var closed = sh.kind === "polygon";
      for (var k = 0; k + 1 < p.length + (closed ? 1 : 0); k++) { group.add(rod(p[k], p[(k + 1) % p.length], 0.003, look)); }
      if (closed && sh.filled) {
        var fan = [];
        for (var j = 1; j + 1 < p.length; j++) { fan.push(p[0], p[j], p[j + 1]); }
        var g = new THREE.BufferGeometry();
        g.setAttribute("position", new THREE.Float32BufferAttribute([].concat.apply([], fan), 3));
        g.computeVertexNormals();
        var fill = new THREE.Mesh(g, material(sh.color, 0.35));
        fill.userData.own = true;
        group.add(fill);
      }
    }
    return group;
  }

  function paintWebgl(w, h) {
    var s = current(), f = frameOf(s), W = webgl;
    W.renderer.setPixelRatio(1);
    W.renderer.setSize(w, h, false);
    (s.arms || []).forEach(function (arm, i) {
      if (!f) { return; }
      bodyPoses(arm, f.q[i]).forEach(function (at, k) {
        W.arms[i][k].position.set(at.p[0], at.p[1], at.p[2]);
        W.arms[i][k].quaternion.set(at.q[1], at.q[2], at.q[3], at.q[0]);
      });
    });
    // The last frame's shapes go, with the polygon fills' own geometries (the rods, dots and
    // cones share the unit ones).
    W.shapes.children.slice().forEach(function (c) {
      c.traverse(function (o) { if (o.userData.own) { o.geometry.dispose(); } });
      W.shapes.remove(c);
    });
    (s.shapes || []).concat(f ? f.shapes || [] : []).forEach(function (sh) { W.shapes.add(webglShape(sh)); });
    var c = camera();
    W.camera.aspect = w / h;
    W.camera.position.set(c.eye[0], c.eye[1], c.eye[2]);
    W.camera.lookAt(cam.target[0], cam.target[1], cam.target[2]);
    W.camera.updateProjectionMatrix();
    W.renderer.render(W.world, W.camera);
  }

  // ---- Both ------------------------------------------------------------------------------

  function usesWebgl() { return webgl !== null && hasRobots(current()); }

  function placeAxisLabels(w, h, ratio) {
    var project = projector(w, h);
    axisLabels.forEach(function (el, i) {
      var tip = [0, 0, 0]; tip[i] = AXIS_LENGTH * 1.12;
      var p = project(tip);
      el.style.display = p ? "block" : "none";
      if (p) { el.style.left = (p.x / ratio) + "px"; el.style.top = (p.y / ratio) + "px"; }
    });
  }

  function draw() {
    var ratio = window.devicePixelRatio || 1, on = usesWebgl(), canvas = on ? gl : flat;
    flat.style.display = on ? "none" : "block";
    gl.style.display = on ? "block" : "none";
    var w = Math.max(1, Math.round(canvas.clientWidth * ratio)), h = Math.max(1, Math.round(canvas.clientHeight * ratio));
    if (canvas.width !== w || canvas.height !== h) { canvas.width = w; canvas.height = h; }
    if (on) { paintWebgl(w, h); } else { paintFlat(w, h); }
    placeAxisLabels(w, h, ratio);
    var s = current(), f = frameOf(s);
    label.textContent = !f ? "no frames" : s.axis === "time" ? "t = " + f.at.toFixed(2) + " s" : "iteration " + Math.round(f.at);
  }

  // What each colour is: the arms, the labelled shapes of the scene, the axes and the grid.
  function buildLegend() {
    var s = current(), rows = [], seen = {};
    function row(color, text, kind) {
      var key = color + "\u0000" + text;
      if (seen[key]) { return; }
      seen[key] = true;
      rows.push({ color: color, text: text, kind: kind });
    }
    var arms = (frameOf(s) || { arms: [] }).arms || [];
    var n = Math.max(arms.length, (s.arms || []).length);
    for (var i = 0; i < n; i++) {
      var robot = (s.arms || [])[i] && view.robots[s.arms[i].robot];
      row(ARM_COLORS[i % ARM_COLORS.length], "arm " + (i + 1) + (robot ? " (" + robot.name + ")" : ""), "arm");
    }
    var shapes = (s.shapes || []).slice();
    (s.frames || []).forEach(function (f) { shapes = shapes.concat(f.shapes || []); });
    shapes.forEach(function (sh) { if (sh.label) { row(sh.color || "#d62728", sh.label, sh.kind); } });
    row(AXIS_COLORS[0], "world x, y, z axes (" + AXIS_LENGTH + " m)", "axes");
    row("#c8c8c0", "ground grid: " + Math.round(GRID_CELL * 1000) + " mm squares", "grid");
    legend.textContent = "";
    rows.forEach(function (r) {
      var div = document.createElement("div"), swatch = document.createElement("span");
      swatch.className = "swatch " + r.kind;
      swatch.style.background = r.kind === "axes" ? "linear-gradient(90deg," + AXIS_COLORS.join(",") + ")" : r.color;
      div.appendChild(swatch);
      div.appendChild(document.createTextNode(r.text));
      legend.appendChild(div);
    });
  }

  function markers() {
    markerBar.innerHTML = "";
    var s = current(), frames = s.frames || [];
    if (frames.length < 2) { return; }
    var t0 = frames[0].at, t1 = frames[frames.length - 1].at;
    var bar = markerBar.getBoundingClientRect(), range = slider.getBoundingClientRect();
    (s.markers || []).forEach(function (m) {
      var span = document.createElement("span");
      span.title = m.label;
      span.style.left = (range.left - bar.left + (range.width * (m.at - t0)) / ((t1 - t0) || 1)) + "px";
      markerBar.appendChild(span);
    });
  }

  function setScene(i) {
    state.scene = Math.max(0, Math.min(scenes().length - 1, i | 0));
    select.value = String(state.scene);
    slider.max = String(Math.max(0, (current().frames || []).length - 1));
    state.frame = 0;
    slider.value = "0";
    fit();
    if (usesWebgl()) { buildWebglScene(); }
    buildLegend();
    markers();
    draw();
  }

  function setFrame(i) {
    var n = (current().frames || []).length;
    state.frame = Math.max(0, Math.min(n - 1, i | 0));
    slider.value = String(state.frame);
    draw();
  }

  function tick(now) {
    if (!state.playing) { return; }
    var s = current(), frames = s.frames || [];
    var dt = s.axis === "time" && frames.length > 1 ? (frames[1].at - frames[0].at) * 1000 : 125;
    if (now - state.clock >= dt) {
      state.clock = now;
      setFrame(state.frame + 1 >= frames.length ? 0 : state.frame + 1);
    }
    window.requestAnimationFrame(tick);
  }

  function toggle() {
    state.playing = !state.playing;
    button.textContent = state.playing ? "pause" : "play";
    if (state.playing) { window.requestAnimationFrame(tick); }
  }

  function listen() {
    select.addEventListener("change", function () { setScene(parseInt(select.value, 10)); });
    slider.addEventListener("input", function () { setFrame(parseInt(slider.value, 10)); });
    button.addEventListener("click", toggle);
    window.addEventListener("keydown", function (e) { if (e.key === " ") { e.preventDefault(); toggle(); } });
    window.addEventListener("resize", function () { markers(); draw(); });
    var drag = null;
    [flat, gl].forEach(function (canvas) {
      canvas.addEventListener("mousedown", function (e) { drag = { x: e.clientX, y: e.clientY, pan: e.shiftKey }; });
      canvas.addEventListener("wheel", function (e) {
        e.preventDefault();
        cam.dist = Math.max(0.2, Math.min(50, cam.dist * Math.exp(0.001 * e.deltaY)));
        draw();
      }, { passive: false });
    });
    window.addEventListener("mouseup", function () { drag = null; });
    window.addEventListener("mousemove", function (e) {
      if (!drag) { return; }
      var dx = e.clientX - drag.x, dy = e.clientY - drag.y;
      drag.x = e.clientX; drag.y = e.clientY;
      if (drag.pan) {
        var c = camera(), k = cam.dist / Math.max(1, (usesWebgl() ? gl : flat).clientHeight);
        cam.target = add(cam.target, add(scale(c.right, -dx * k), scale(c.up, dy * k)));
      } else {
        cam.yaw -= dx * 0.01;
        cam.pitch = Math.max(-1.45, Math.min(1.45, cam.pitch + dy * 0.01));
      }
      draw();
    });
  }

  var title = document.getElementById("title");
  title.textContent = view.title || "";
  scenes().forEach(function (s, i) {
    var o = document.createElement("option");
    o.value = String(i); o.textContent = s.name;
    select.appendChild(o);
  });
  webgl = startWebgl();
  listen();
  setScene(parseInt(params.get("scene") || "0", 10) || 0);
  if (params.get("frame")) { setFrame(parseInt(params.get("frame"), 10)); }
  // For scripts and tests: the page's state and controls.
  window.cdtsView = {
    setScene: setScene,
    setFrame: setFrame,
    frames: function () { return (current().frames || []).length; },
    scenes: function () { return scenes().length; },
    frame: function () { return state.frame; },
    scene: function () { return state.scene; },
    // "webgl" when the current scene's robots are drawn from their meshes, else "canvas".
    renderer: function () { return usesWebgl() ? "webgl" : "canvas"; },
    // Triangles of the last WebGL drawing (0 on the canvas): what the camera saw of the scene.
    triangles: function () { return usesWebgl() ? webgl.renderer.info.render.triangles : 0; },
    // Triangles of the arms' meshes in the scene (0 on the canvas).
    meshTriangles: function () {
      if (!usesWebgl()) { return 0; }
      var n = 0;
      webgl.arms.forEach(function (bodies) {
        bodies.forEach(function (b) { b.children.forEach(function (m) { n += m.geometry.index.count / 3; }); });
      });
      return n;
    },
    legend: function () { return Array.from(legend.children).map(function (d) { return d.textContent; }); },
    // The points of arm `i` in the current frame, as the result gives them.
    armPoints: function (i) { var f = frameOf(current()); return f && f.arms[i] ? f.arms[i] : []; },
    // The world origin of every body of arm `i` in the current frame, as the page places its
    // meshes (the base, then each moving joint's frame).
    bodyOrigins: function (i) {
      var s = current(), f = frameOf(s);
      return f && s.arms && s.arms[i] ? bodyPoses(s.arms[i], f.q[i]).map(function (b) { return b.p; }) : [];
    }
  };
})();
