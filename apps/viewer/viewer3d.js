// The replay viewer's 3D view (three.js r111, non-module build: the global THREE, from
// Debian's libjs-three; viewer.js loads it, see index.html). The replay is in table
// coordinates, metres, z up; the scene keeps them: the table is the plane z = 0.
//
// Each link is a THREE.Group posed by the frame's `links3d` (position + quaternion); its
// bodies are meshes placed in it by their `origin3d`, so the arm is drawn through the same
// scene graph a user orbits. The tool marker is a child of the last link at `tool_offset`:
// its world position, which the page reports in data-tool, is the forward kinematics the
// scene graph computed, not a number copied from the replay. Replays written before the 3D
// fields existed are drawn from their planar fields (flat bodies on z = 0).
"use strict";

window.Viewer3d = (() => {
  const PATH_COLOURS = { grasp: 0x888888, deliver: 0xd9480f, disengage: 0x1c7ed6, approach: 0x888888,
                         sweep: 0xd9480f, rest: 0x1c7ed6, move: 0x2f9e44 };
  const PIECE_COLOURS = { blue: 0x2b6cd6, green: 0x2f9e44, other: 0xb08040 };

  // [x, y, heading] (planar) as [x, y, z, qx, qy, qz, qw].
  const fromPlanar = ([x, y, a]) => [x, y, 0, 0, 0, Math.sin(a / 2), Math.cos(a / 2)];

  function place(object, pose) {
    object.position.set(pose[0], pose[1], pose[2]);
    object.quaternion.set(pose[3], pose[4], pose[5], pose[6]);
  }

  // The solid of a body or object; one from the planar fields when the replay has none.
  function solidOf(thing, flatHeight) {
    if (thing.solid) return thing.solid;
    if (thing.shape === "box") return { shape: "box", size: [thing.size[0], thing.size[1], flatHeight] };
    return { shape: "cylinder", radius: thing.radius || 0.01, length: flatHeight };
  }

  // A mesh (or, for a point cloud or a bounding box, lines) of a solid in its own frame.
  function solidMesh(solid, material) {
    switch (solid.shape) {
      case "box":
        return new THREE.Mesh(new THREE.BoxBufferGeometry(...solid.size), material);
      case "cylinder": {
        // three's cylinders run along y; the replay's along z.
        const g = new THREE.CylinderBufferGeometry(solid.radius, solid.radius, solid.length, 32);
        g.rotateX(Math.PI / 2);
        return new THREE.Mesh(g, material);
      }
      case "sphere":
        return new THREE.Mesh(new THREE.SphereBufferGeometry(solid.radius, 24, 16), material);
      default:
        break;
    }
    if (solid.vertices && solid.triangles && solid.triangles.length) {
      const g = new THREE.BufferGeometry();
      g.setAttribute("position", new THREE.Float32BufferAttribute(solid.vertices.flat(), 3));
      g.setIndex(solid.triangles.flat());
      g.computeVertexNormals();
      return new THREE.Mesh(g, material);
    }
    if (solid.vertices) {  // vertices only: the collision world uses their hull
      const g = new THREE.BufferGeometry();
      g.setAttribute("position", new THREE.Float32BufferAttribute(solid.vertices.flat(), 3));
      return new THREE.Points(g, new THREE.PointsMaterial({ color: material.color, size: 0.005 }));
    }
    if (solid.bounds) {  // a large mesh: its bounding box, as a wireframe
      const [low, high] = solid.bounds;
      const g = new THREE.BoxBufferGeometry(high[0] - low[0], high[1] - low[1], high[2] - low[2]);
      g.translate((high[0] + low[0]) / 2, (high[1] + low[1]) / 2, (high[2] + low[2]) / 2);
      return new THREE.LineSegments(new THREE.EdgesGeometry(g), new THREE.LineBasicMaterial({ color: material.color }));
    }
    return new THREE.Group();  // a mesh the replay has no points of
  }

  function line(points, colour) {
    const g = new THREE.BufferGeometry().setFromPoints(points.map((p) => new THREE.Vector3(p[0], p[1], p[2] || 0)));
    return new THREE.Line(g, new THREE.LineBasicMaterial({ color: colour }));
  }

  // How far from the base the replay reaches (links, tool, objects), to frame the camera.
  function extentOf(replay) {
    let extent = 0.3;
    const grow = (p) => { extent = Math.max(extent, Math.hypot(p[0], p[1], p[2] || 0)); };
    for (const f of replay.frames) {
      for (const p of f.links3d || f.links) grow(p);
      if (f.tool3d || f.tool) grow(f.tool3d || f.tool);
    }
    for (const o of replay.objects) grow(o.position);
    return extent;
  }

  function create(container, replay, colourOf) {
    const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    container.appendChild(renderer.domElement);
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0xf4f1ea);
    scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8070, 0.75));
    const sun = new THREE.DirectionalLight(0xffffff, 0.6);
    sun.position.set(1, -1.5, 3);
    scene.add(sun);

    const extent = extentOf(replay);
    const camera = new THREE.PerspectiveCamera(40, 1, extent / 100, extent * 50);
    camera.up.set(0, 0, 1);  // z up, as in the replay
    const target = new THREE.Vector3(0, 0, extent * 0.25);
    camera.position.copy(target).add(new THREE.Vector3(1.3, -1.6, 1.0).multiplyScalar(extent * 1.45));
    const controls = new THREE.OrbitControls(camera, renderer.domElement);
    controls.target.copy(target);
    controls.enableKeys = false;  // the arrow keys step through frames (viewer.js), not pan
    controls.update();

    // The table: a plane at z = 0 with a 10 cm grid (GridHelper lies in x-z: turned into x-y).
    const half = Math.ceil(extent * 1.6 * 10) / 10;
    const table = new THREE.Mesh(new THREE.PlaneBufferGeometry(2 * half, 2 * half),
                                 new THREE.MeshLambertMaterial({ color: 0xe9e4d8 }));
    scene.add(table);
    const grid = new THREE.GridHelper(2 * half, Math.round(20 * half), 0xb8b0a0, 0xd4cdbf);
    grid.rotateX(Math.PI / 2);
    grid.position.z = 0.0005;  // just above the plane, so it does not flicker
    scene.add(grid);
    scene.add(new THREE.AxesHelper(0.1));

    if (replay.board) {
      const { centre, pitch, angle } = replay.board;
      const c = Math.cos(angle), s = Math.sin(angle);
      const at = (u, v) => [centre[0] + c * u - s * v, centre[1] + s * u + c * v, 0.001];
      for (const k of [-0.5, 0.5]) {
        scene.add(line([at(k * pitch, -1.5 * pitch), at(k * pitch, 1.5 * pitch)], 0xd0479a));
        scene.add(line([at(-1.5 * pitch, k * pitch), at(1.5 * pitch, k * pitch)], 0xd0479a));
      }
    }

    // The arm: a group per link, a mesh per body.
    const arm = new THREE.Group();
    scene.add(arm);
    const linkMaterial = new THREE.MeshLambertMaterial({ color: 0x9aa0a8 });
    const baseMaterial = new THREE.MeshLambertMaterial({ color: 0x5a606a });
    const links = replay.links.map((link, i) => {
      const group = new THREE.Group();
      group.name = link.name;
      for (const body of link.bodies) {
        const mesh = solidMesh(solidOf(body, 0.02), i === 0 ? baseMaterial : linkMaterial);
        place(mesh, body.origin3d || fromPlanar(body.origin));
        group.add(mesh);
      }
      arm.add(group);
      return group;
    });
    // The tool frame: a red ball on the last link, or (no tool offset) where the frame says.
    const tool = new THREE.Mesh(new THREE.SphereBufferGeometry(Math.max(0.006, extent / 100), 16, 12),
                                new THREE.MeshLambertMaterial({ color: 0xd01010 }));
    tool.add(new THREE.AxesHelper(Math.max(0.04, extent / 15)));  // the tool frame's axes: x red, y green, z blue
    const toolOnLink = replay.tool_offset && links.length > 0;
    if (toolOnLink) {
      place(tool, replay.tool_offset);
      links[links.length - 1].add(tool);
    } else {
      scene.add(tool);
    }

    // The objects, each described once; a frame gives where each is (on the table plane).
    const objects = new Map();
    for (const o of replay.objects) {
      const material = new THREE.MeshLambertMaterial({ color: PIECE_COLOURS[colourOf(o.name)] });
      const solid = solidOf(o, 0.03);
      const group = new THREE.Group();
      group.add(solidMesh(solid, material));
      group.userData.z = o.z !== undefined ? o.z : (solid.length || 0) / 2;
      objects.set(o.name, group);
      scene.add(group);
    }

    const paths = new THREE.Group();  // the shown event's tool paths and relocations
    scene.add(paths);
    let shownEvent;

    function draw() { renderer.render(scene, camera); }
    controls.addEventListener("change", draw);

    function resize() {
      if (container.hidden) return;  // sized again when shown (viewer.js calls resize)
      const width = container.clientWidth || 800, height = container.clientHeight || 600;
      renderer.setSize(width, height);
      camera.aspect = width / height;
      camera.updateProjectionMatrix();
      draw();
    }
    window.addEventListener("resize", resize);

    function update(frame, event) {
      replay.links.forEach((link, i) => {
        const pose = frame ? (frame.links3d ? frame.links3d[i] : fromPlanar(frame.links[i])) : [0, 0, 0, 0, 0, 0, 1];
        place(links[i], pose);
      });
      if (!toolOnLink && frame) place(tool, frame.tool3d || fromPlanar(frame.tool || [0, 0, 0]));
      const seen = frame ? frame.objects : replay.objects;
      for (const group of objects.values()) group.visible = false;
      for (const o of seen) {
        const group = objects.get(o.name);
        if (!group) continue;
        group.visible = true;
        group.position.set(o.position[0], o.position[1], group.userData.z);
        group.rotation.set(0, 0, o.yaw || 0);
      }
      if (event !== shownEvent) {  // rebuilt only when the shown event changes
        shownEvent = event;
        for (const child of [...paths.children]) {
          paths.remove(child);
          child.geometry.dispose();
        }
        for (const path of (event && event.paths) || [])
          paths.add(line(path.points3d || path.points, PATH_COLOURS[path.name] || 0x555555));
        for (const r of (event && event.relocations) || []) {
          paths.add(line([[...r.from, 0.004], [...r.to, 0.004]], 0x7048e8));
          if (r.restored) paths.add(line([[...r.to, 0.006], [...r.from, 0.006]], 0xae3ec9));
        }
      }
      scene.updateMatrixWorld(true);
      // What the page drew, for tests and for anyone inspecting it.
      const at = tool.getWorldPosition(new THREE.Vector3());
      // The link meshes in the scene graph (the tool marker on the last link is not one).
      container.dataset.linkMeshes = links.reduce((n, g) => n + g.children.filter((c) => c !== tool).length, 0);
      container.dataset.tool = [at.x, at.y, at.z].map((v) => v.toFixed(6)).join(" ");
      container.dataset.objects = [...objects.values()].filter((g) => g.visible).length;
      draw();
    }

    // Another replay loaded: let go of the WebGL context (a page has only a few).
    function dispose() {
      window.removeEventListener("resize", resize);
      controls.dispose();
      renderer.dispose();
      renderer.forceContextLoss();
    }

    return { update, resize, dispose };
  }

  return { create };
})();
