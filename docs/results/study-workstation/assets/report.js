// tarsus report page: fitness plots (uPlot) and the leg viewer (three.js r147, classic
// builds: the page runs from file:// with no server and no network).
(function () {
  'use strict';
  const data = JSON.parse(document.getElementById('tarsus-data').textContent);
  const envColour = ['#b5651d', '#6c757d', '#1f77b4', '#2ca02c', '#9467bd', '#d62728'];
  const colourOf = (env) => envColour[Math.max(0, data.environments.indexOf(env)) % envColour.length];

  // ---- Fitness plots: one per environment, best / mean / worst with ± se bands.
  function plotFitness() {
    const host = document.getElementById('plots');
    const metrics = [['best', '#1b9e77'], ['mean', '#7570b3'], ['worst', '#d95f02']];
    const width = Math.max(360, Math.min(620, (host.clientWidth || 1200) / Math.min(2, data.fitness.length) - 20));
    for (const c of data.fitness) {
      const box = document.createElement('div');
      box.className = 'plot';
      const n = c.repeat_convergence_generation.length;
      box.innerHTML = '<h4>' + c.env + ' (' + n + (n === 1 ? ' repeat' : ' repeats') + '; ' +
        (c.still_improving ? 'still improving at generation ' : 'converged at generation ') +
        c.convergence_generation + ')</h4>';
      host.appendChild(box);
      const cols = [c.generation];
      const series = [{ label: 'generation' }];
      const bands = [];
      for (const [m, colour] of metrics) {
        const mean = c[m].mean, se = c[m].se;
        const hi = mean.map((v, i) => (v === null ? null : v + (se[i] || 0)));
        const lo = mean.map((v, i) => (v === null ? null : v - (se[i] || 0)));
        const base = cols.length;
        cols.push(mean, hi, lo);
        series.push({ label: m, stroke: colour, width: 2 },
                    { label: m + '+se', stroke: 'transparent' },
                    { label: m + '-se', stroke: 'transparent' });
        bands.push({ series: [base + 1, base + 2], fill: colour + '33' });
      }
      new uPlot({
        width: width, height: 280, series: series, bands: bands, legend: { show: false },
        scales: { x: { time: false } },
        axes: [{ label: 'generation', incrs: [1, 2, 5, 10, 20, 50, 100, 200, 500] }, { label: 'fitness (lower is better)', size: 70 }],
      }, cols, box);
      const legend = document.createElement('div');
      legend.className = 'legend';
      legend.innerHTML = metrics.map(([m, col]) => '<span><i style="background:' + col + '"></i>' + m + ' ± se</span>').join('');
      box.appendChild(legend);
    }
  }

  // ---- Leg viewer: all best legs in one scene, rows = environments, columns = repeats.
  function labelSprite(text) {
    const canvas = document.createElement('canvas');
    canvas.width = 512; canvas.height = 96;
    const g = canvas.getContext('2d');
    g.fillStyle = '#222'; g.font = 'bold 44px sans-serif'; g.textAlign = 'center'; g.textBaseline = 'middle';
    g.fillText(text, 256, 48);
    const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: new THREE.CanvasTexture(canvas), depthTest: false }));
    sprite.scale.set(80, 15, 1);
    return sprite;
  }

  function viewer() {
    const host = document.getElementById('viewer');
    const list = document.getElementById('leg-files');
    for (const leg of data.legs) {
      const li = document.createElement('li');
      li.innerHTML = '<a href="' + leg.file + '">' + leg.label + '</a> (<a href="' + leg.page + '">run page</a>) — fitness ' +
        (leg.fitness === null ? 'rejected' : leg.fitness.toPrecision(4)) + ', ' + leg.voxels + ' voxels';
      list.appendChild(li);
    }
    let renderer;
    try {
      renderer = new THREE.WebGLRenderer({ antialias: true });
    } catch (e) {
      host.innerHTML = '<div class="msg">WebGL is not available in this browser: the 3D viewer is off (STL files are listed below).</div>';
      return;
    }
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.setSize(host.clientWidth, host.clientHeight);
    renderer.setClearColor(0xfafafa);
    host.appendChild(renderer.domElement);
    const scene = new THREE.Scene();
    scene.add(new THREE.HemisphereLight(0xffffff, 0x888888, 0.9));
    const sun = new THREE.DirectionalLight(0xffffff, 0.6);
    sun.position.set(200, 300, 400);
    scene.add(sun);
    const camera = new THREE.PerspectiveCamera(35, host.clientWidth / host.clientHeight, 1, 20000);
    const controls = new THREE.OrbitControls(camera, renderer.domElement);

    const spacingX = 110, spacingY = 230;
    const column = {};
    const select = document.getElementById('leg-select');
    const groups = [];
    data.legs.forEach((leg, idx) => {
      const row = Math.max(0, data.environments.indexOf(leg.env));
      column[leg.env] = (column[leg.env] || 0) + 1;
      const col = column[leg.env] - 1;
      const group = new THREE.Group();
      if (leg.triangles.length > 0) {
        const geom = new THREE.BufferGeometry();
        // Grid frame (mm): y runs down the leg from its top face, so flip y to hang it.
        const v = Float32Array.from(leg.vertices_mm, (x, i) => (i % 3 === 1 ? -x : x));
        geom.setAttribute('position', new THREE.BufferAttribute(v, 3));
        geom.setIndex(leg.triangles);
        geom.scale(1, 1, 1);
        // The y flip mirrors the leg: reverse the winding back to outward normals.
        const idxs = geom.index.array;
        for (let t = 0; t < idxs.length; t += 3) { const a = idxs[t + 1]; idxs[t + 1] = idxs[t + 2]; idxs[t + 2] = a; }
        geom.computeVertexNormals();
        const mesh = new THREE.Mesh(geom, new THREE.MeshStandardMaterial({ color: colourOf(leg.env), roughness: 0.6, metalness: 0.05 }));
        mesh.position.set(-40, 0, -40);  // centre the 80 × 80 mm cross-section on the column
        group.add(mesh);
      }
      const label = labelSprite(leg.label);
      label.position.set(0, 22, 0);
      group.add(label);
      group.position.set(col * spacingX, -row * spacingY, 0);
      group.userData.home = group.position.clone();
      scene.add(group);
      groups.push(group);
      const opt = document.createElement('option');
      opt.value = String(idx); opt.textContent = leg.label;
      select.appendChild(opt);
    });

    function frame(objects) {
      const box = new THREE.Box3();
      objects.forEach((o) => box.expandByObject(o));
      const centre = box.getCenter(new THREE.Vector3());
      const size = box.getSize(new THREE.Vector3());
      const fit = Math.max(size.y, size.x / camera.aspect) / (2 * Math.tan((camera.fov * Math.PI) / 360));
      camera.position.set(centre.x + 0.35 * fit, centre.y + 0.25 * fit, centre.z + 1.15 * fit + size.z);
      controls.target.copy(centre);
      controls.update();
    }
    select.addEventListener('change', () => {
      if (select.value === 'all') {
        groups.forEach((g) => { g.visible = true; g.position.copy(g.userData.home); });
        frame(groups);
      } else {
        const k = Number(select.value);
        groups.forEach((g, i) => { g.visible = i === k; });
        frame([groups[k]]);
      }
    });
    frame(groups);
    window.addEventListener('resize', () => {
      renderer.setSize(host.clientWidth, host.clientHeight);
      camera.aspect = host.clientWidth / host.clientHeight;
      camera.updateProjectionMatrix();
    });
    (function loop() { controls.update(); renderer.render(scene, camera); requestAnimationFrame(loop); })();
    // For tests/report/browser_check.mjs: render on demand and read the pixels back.
    window.tarsusViewer = { renderer: renderer, scene: scene, camera: camera,
                            meshes: data.legs.filter((l) => l.triangles.length > 0).length };
    window.tarsusViewerReady = true;
  }

  try { plotFitness(); } catch (e) { document.getElementById('plots').textContent = 'plot failed: ' + e; }
  viewer();
})();
