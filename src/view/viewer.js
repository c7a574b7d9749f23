// The viewer page's script (docs/viewer.md): builds the scene from the page's JSON (every position already
// computed by crplan, so no kinematics here), animates the paths and fills the state panel.
// URL fragment options, e.g. #t=0.5&ghosts=0: t (time on the slider, 0…1), clearance=1 (colour by
// clearance), ghosts=0 (hide start, waypoints and goal), size=WxH (a drawing of that size, whatever the
// window's), bench=N (render N frames at load and report the mean frame time in #crplan-probe).
(function () {
    'use strict';

    const data = JSON.parse(document.getElementById('crplan-data').textContent);
    const options = new URLSearchParams(window.location.hash.slice(1));

    const sectionColours = [0xd62728, 0x2ca02c, 0x1f77b4, 0xff7f0e, 0x9467bd, 0x8c564b];
    const pathColours = [0xffffff, 0xffd92f, 0xe377c2, 0x17becf];
    const ghostColours = { start: 0xffffff, goal: 0x66e0ff, waypoint: 0xffd92f };
    const obstacleColour = 0xc8b99a;
    const clearanceScale = 10; // cm: at or beyond it the body is green
    const secondsAtOneX = 10; // one pass over a path at speed 1×

    const vector = (p) => new THREE.Vector3(p[0], p[1], p[2]);
    const pointAt = (flat, k) => new THREE.Vector3(flat[3 * k], flat[3 * k + 1], flat[3 * k + 2]);

    // ---- renderer, camera, lights ----
    // The drawing's size in CSS pixels: the window's, or fixed by #size=WxH (the same picture in every
    // browser window, for screenshots and the tests).
    const fixedSize = /^([0-9]+)x([0-9]+)$/.exec(options.get('size') || '');
    const drawingSize = () => fixedSize ? [parseInt(fixedSize[1], 10), parseInt(fixedSize[2], 10)]
                                        : [window.innerWidth, window.innerHeight];
    const container = document.getElementById('view');
    const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio);
    renderer.setSize(drawingSize()[0], drawingSize()[1]);
    renderer.localClippingEnabled = true;
    container.appendChild(renderer.domElement);

    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0x20242a);
    scene.add(new THREE.AmbientLight(0xffffff, 0.55));
    const sun = new THREE.DirectionalLight(0xffffff, 0.6);
    sun.position.set(0.4, -0.6, 1.0);
    scene.add(sun);

    const camera = new THREE.PerspectiveCamera(45, drawingSize()[0] / drawingSize()[1], 0.1, 1e5);
    camera.up.set(0, 0, 1); // world z is up (cm)
    const controls = new THREE.OrbitControls(camera, renderer.domElement);

    const armBox = new THREE.Box3(vector(data.armBox.min), vector(data.armBox.max));
    const sceneBox = new THREE.Box3(vector(data.bounds.min), vector(data.bounds.max));

    // Frames the arm (every shown configuration), not the whole map, from above at an angle.
    function resetView() {
        const sphere = armBox.getBoundingSphere(new THREE.Sphere());
        const distance = 1.15 * sphere.radius / Math.sin(camera.fov / 2 * Math.PI / 180);
        const direction = new THREE.Vector3(0.6, 1.0, 1.6).normalize();
        controls.target.copy(sphere.center);
        camera.position.copy(sphere.center).addScaledVector(direction, distance);
        camera.near = distance / 100;
        camera.far = distance + 4 * sceneBox.getSize(new THREE.Vector3()).length();
        camera.updateProjectionMatrix();
        controls.update();
    }

    // ---- obstacles ----
    const clipPlane = new THREE.Plane(new THREE.Vector3(0, 0, -1), Infinity);
    // Closed solids show their front faces only (half the pixels of a voxel map); open surfaces (meshes,
    // an infinite cylinder's open tube) both sides.
    const obstacleMaterial = new THREE.MeshLambertMaterial({ color: obstacleColour, clippingPlanes: [clipPlane] });
    const surfaceMaterial = new THREE.MeshLambertMaterial({ color: obstacleColour, clippingPlanes: [clipPlane],
                                                            side: THREE.DoubleSide });
    const yAxis = new THREE.Vector3(0, 1, 0);

    // A mesh along the segment a→b, made from a geometry of height 1 along y centred at the origin.
    function placeAlong(object, a, b) {
        const direction = new THREE.Vector3().subVectors(b, a);
        const length = direction.length();
        object.position.addVectors(a, b).multiplyScalar(0.5);
        if (length > 0)
            object.quaternion.setFromUnitVectors(yAxis, direction.divideScalar(length));
        object.scale.set(1, Math.max(length, 1e-6), 1);
    }

    // An octomap's exposed voxel faces (crplan wrote each leaf's face bits: -x, +x, -y, +y, -z, +z) as one
    // indexed mesh: one draw call, and no triangle that lies between two occupied cells (docs/viewer.md).
    function exposedFaceGeometry(o) {
        const rotation = new THREE.Quaternion().fromArray(o.rotation);
        let faceCount = 0;
        for (const voxels of o.voxels)
            for (const bits of voxels.faces)
                faceCount += faceBitCounts[bits];
        const positions = new Float32Array(12 * faceCount), normals = new Float32Array(12 * faceCount);
        const indices = new Uint32Array(6 * faceCount);
        const corner = new THREE.Vector3();
        let face = 0;
        for (const voxels of o.voxels) {
            const corners = faceCorners(voxels.size, rotation);
            voxels.faces.forEach((bits, i) => {
                const centre = pointAt(voxels.centres, i);
                for (let k = 0; k < 6; ++k) {
                    if (!(bits & (1 << k)))
                        continue;
                    corners[k].offsets.forEach((offset, c) => {
                        corner.addVectors(centre, offset).toArray(positions, 12 * face + 3 * c);
                        corners[k].normal.toArray(normals, 12 * face + 3 * c);
                    });
                    quadTriangles.forEach((c, j) => { indices[6 * face + j] = 4 * face + c; });
                    ++face;
                }
            });
        }
        const geometry = new THREE.BufferGeometry();
        geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
        geometry.setAttribute('normal', new THREE.BufferAttribute(normals, 3));
        geometry.setIndex(new THREE.BufferAttribute(indices, 1));
        return geometry;
    }

    const faceDirections = [0, 1, 2, 3, 4, 5];
    const quadTriangles = [0, 1, 2, 0, 2, 3];
    const faceBitCounts = Array.from({ length: 64 }, (_, bits) => faceDirections.filter((k) => bits & (1 << k)).length);

    // For each face of a cube of edge `size` (rotated as the map): its outward normal and its four corners
    // from the centre, counter-clockwise seen from outside (three.js' front side).
    function faceCorners(size, rotation) {
        const half = size / 2;
        return faceDirections.map((k) => {
            const axis = k >> 1, sign = k & 1 ? 1 : -1;
            const u = (axis + 1) % 3, v = (axis + 2) % 3;
            const square = sign > 0 ? [[-1, -1], [1, -1], [1, 1], [-1, 1]] : [[-1, -1], [-1, 1], [1, 1], [1, -1]];
            const offsets = square.map(([a, b]) => {
                const offset = new THREE.Vector3();
                offset.setComponent(axis, sign * half);
                offset.setComponent(u, a * half);
                offset.setComponent(v, b * half);
                return offset.applyQuaternion(rotation);
            });
            const normal = new THREE.Vector3().setComponent(axis, sign).applyQuaternion(rotation);
            return { normal: normal, offsets: offsets };
        });
    }

    const obstacleBuilders = {
        sphere: (o) => {
            const m = new THREE.Mesh(new THREE.SphereBufferGeometry(o.radius, 48, 24), obstacleMaterial);
            m.position.copy(vector(o.center));
            return m;
        },
        box: (o) => {
            const m = new THREE.Mesh(new THREE.BoxBufferGeometry(o.size[0], o.size[1], o.size[2]), obstacleMaterial);
            m.position.copy(vector(o.center));
            m.quaternion.fromArray(o.rotation);
            return m;
        },
        cylinder: (o) => {
            const m = new THREE.Mesh(new THREE.CylinderBufferGeometry(o.radius, o.radius, 1, 48, 1, o.infinite),
                                     o.infinite ? surfaceMaterial : obstacleMaterial);
            const half = vector(o.axis).multiplyScalar(o.length / 2);
            const centre = vector(o.center);
            placeAlong(m, centre.clone().sub(half), centre.clone().add(half));
            return m;
        },
        capsule: (o) => {
            const group = new THREE.Group();
            const a = vector(o.a), b = vector(o.b);
            const tube = new THREE.Mesh(new THREE.CylinderBufferGeometry(o.radius, o.radius, 1, 48, 1, true),
                                        obstacleMaterial);
            placeAlong(tube, a, b);
            group.add(tube);
            for (const end of [a, b]) {
                const cap = new THREE.Mesh(new THREE.SphereBufferGeometry(o.radius, 48, 24), obstacleMaterial);
                cap.position.copy(end);
                group.add(cap);
            }
            return group;
        },
        mesh: (o) => {
            const geometry = new THREE.BufferGeometry();
            geometry.setAttribute('position', new THREE.Float32BufferAttribute(o.vertices, 3));
            geometry.setIndex(o.triangles);
            geometry.computeVertexNormals();
            return new THREE.Mesh(geometry, surfaceMaterial);
        },
        octomap: (o) => new THREE.Mesh(exposedFaceGeometry(o), obstacleMaterial),
    };
    for (const o of data.obstacles)
        scene.add(obstacleBuilders[o.type](o));

    // ---- the arm: per section a chain of capsules of its radius, as the collision body ----
    class ArmView {
        constructor(colours, opacity) {
            this.group = new THREE.Group();
            this.colours = colours;
            this.sections = data.robot.sections.map((section, i) => {
                const material = new THREE.MeshLambertMaterial({ color: colours[i % colours.length],
                                                                 transparent: opacity < 1, opacity: opacity,
                                                                 depthWrite: opacity >= 1 });
                const points = data.configurations[0].state.body[i].length / 3;
                const tubes = new THREE.InstancedMesh(
                    new THREE.CylinderBufferGeometry(section.radius, section.radius, 1, 24, 1, true), material,
                    points - 1);
                const joints = new THREE.InstancedMesh(new THREE.SphereBufferGeometry(section.radius, 24, 12),
                                                       material, points);
                for (const m of [tubes, joints]) {
                    m.frustumCulled = false;
                    this.group.add(m);
                }
                return { material: material, tubes: tubes, joints: joints };
            });
            const endMaterial = new THREE.MeshLambertMaterial({ color: 0x111111, transparent: opacity < 1,
                                                                opacity: Math.min(1, 2 * opacity) });
            this.ends = data.robot.sections.map(() => {
                const m = new THREE.Mesh(new THREE.SphereBufferGeometry(1.2, 16, 8), endMaterial);
                this.group.add(m);
                return m;
            });
        }

        // The body between states a and b (b = a, w = 0 for one state), points blended linearly.
        show(a, b, w) {
            const placer = new THREE.Object3D();
            const identity = new THREE.Quaternion();
            this.sections.forEach((section, i) => {
                const pa = a.body[i], pb = b.body[i];
                const points = [];
                for (let k = 0; k < pa.length / 3; ++k)
                    points.push(pointAt(pa, k).lerp(pointAt(pb, k), w));
                points.forEach((p, k) => {
                    placer.position.copy(p);
                    placer.quaternion.copy(identity);
                    placer.scale.set(1, 1, 1);
                    placer.updateMatrix();
                    section.joints.setMatrixAt(k, placer.matrix);
                    if (k > 0) {
                        placeAlong(placer, points[k - 1], p);
                        placer.updateMatrix();
                        section.tubes.setMatrixAt(k - 1, placer.matrix);
                    }
                });
                section.tubes.instanceMatrix.needsUpdate = true;
                section.joints.instanceMatrix.needsUpdate = true;
            });
            this.ends.forEach((m, i) => m.position.copy(vector(a.ends[i]).lerp(vector(b.ends[i]), w)));
        }

        // Section colours, or every section in the clearance colour (null: nothing to meet).
        colourBy(clearance) {
            this.sections.forEach((section, i) => {
                if (clearance === undefined)
                    section.material.color.setHex(this.colours[i % this.colours.length]);
                else
                    section.material.color.copy(clearanceColour(clearance));
            });
        }
    }

    function clearanceColour(clearance) {
        const share = clearance === null ? 1 : Math.min(1, clearance / clearanceScale);
        return new THREE.Color().setHSL(share / 3, 0.85, 0.5);
    }

    // ---- ghosts: start, waypoints, goal (with its tolerance around each goal end-point) ----
    const ghosts = new THREE.Group();
    for (const c of data.configurations) {
        const kind = c.label.startsWith('waypoint') ? 'waypoint' : c.label;
        const colour = ghostColours[kind];
        const arm = new ArmView(data.robot.sections.map(() => colour), 0.22);
        arm.show(c.state, c.state, 0);
        ghosts.add(arm.group);
        if (c.tolerance !== undefined)
            for (const end of c.state.ends) {
                const region = new THREE.Mesh(new THREE.SphereBufferGeometry(c.tolerance, 24, 12),
                                              new THREE.MeshBasicMaterial({ color: colour, wireframe: true,
                                                                            transparent: true, opacity: 0.15 }));
                region.position.copy(vector(end));
                ghosts.add(region);
            }
    }
    scene.add(ghosts);

    // ---- paths: an arm each, its tip's trace, and the legend ----
    const paths = data.paths.map((path, p) => {
        const colours = sectionColours.map((c) => new THREE.Color(c).lerp(new THREE.Color(pathColours[p % 4]),
                                                                          p === 0 ? 0 : 0.35).getHex());
        const arm = new ArmView(colours, 1);
        const tip = data.robot.sections.length - 1;
        const trace = new THREE.Line(
            new THREE.BufferGeometry().setFromPoints(path.frames.map((s) => vector(s.ends[tip]))),
            new THREE.LineBasicMaterial({ color: pathColours[p % 4] }));
        arm.group.add(trace);
        scene.add(arm.group);
        return { data: path, arm: arm, colour: pathColours[p % 4] };
    });
    let selected = 0;

    // ---- grid (10 cm) and axes at the base ----
    const reach = data.robot.reach;
    const cells = 2 * Math.ceil(reach / 10);
    const grid = new THREE.GridHelper(10 * cells, cells, 0x606060, 0x3a3a3a);
    grid.rotation.x = Math.PI / 2; // GridHelper lies in three.js' xz plane; ours is the world xy plane
    grid.position.copy(vector(data.robot.base));
    scene.add(grid);
    const axes = new THREE.AxesHelper(reach / 2);
    axes.position.copy(vector(data.robot.base));
    scene.add(axes);

    // ---- the page's controls ----
    const element = (id) => document.getElementById(id);
    element('scene-name').textContent = data.scene + ' · ' + data.robot.name;
    element('clearance-scale').textContent = clearanceScale;
    element('scale-note').textContent = 'cm · grid ' + (10 * cells) + ' cm wide, 10 cm cells · axes x red, y green, ' +
                                        'z blue, ' + (reach / 2).toFixed(0) + ' cm';

    const legend = element('legend');
    paths.forEach((path, p) => {
        const row = document.createElement('div');
        const swatch = '<span class="swatch" style="background:#' + new THREE.Color(path.colour).getHexString() +
                       '"></span>';
        row.innerHTML = '<label><input type="checkbox" checked> ' + swatch + '</label> ' +
                        '<label><input type="radio" name="selected"' + (p === 0 ? ' checked' : '') + '> </label>';
        row.querySelector('label').append(path.data.label + ' (' + path.data.stateFrames.length + ' states)');
        row.querySelector('input[type=checkbox]').addEventListener('change', (e) => {
            path.arm.group.visible = e.target.checked;
            redraw();
        });
        row.querySelector('input[type=radio]').addEventListener('change', () => {
            selected = p;
            update();
        });
        legend.appendChild(row);
    });
    if (paths.length === 0) {
        legend.innerHTML = '<span class="muted">no path given (crplan view SCENE --path P.json)</span>';
        element('timeline').style.display = 'none';
    }

    const hasMap = data.obstacles.length > 0;
    const clipRange = [sceneBox.min.z, sceneBox.max.z];
    const clip = element('clip');
    function setClip() {
        const z = clipRange[0] + (clipRange[1] - clipRange[0]) * clip.value / 1000;
        clipPlane.constant = clip.value >= 1000 ? Infinity : z;
        element('clip-value').textContent = clip.value >= 1000 ? '(all)' : z.toFixed(0) + ' cm';
        redraw();
    }
    clip.addEventListener('input', setClip);
    if (!hasMap)
        element('clip-row').style.display = 'none';
    // A map with a ceiling (an octomap of a building) starts cut just above the arm, so it can be seen.
    if (data.obstacles.some((o) => o.type === 'octomap'))
        clip.value = Math.round(1000 * (armBox.max.z + 20 - clipRange[0]) / (clipRange[1] - clipRange[0]));

    const showGhosts = element('ghosts');
    showGhosts.checked = options.get('ghosts') !== '0';
    ghosts.visible = showGhosts.checked;
    showGhosts.addEventListener('change', () => {
        ghosts.visible = showGhosts.checked;
        redraw();
    });
    const byClearance = element('by-clearance');
    byClearance.checked = options.get('clearance') === '1';
    byClearance.addEventListener('change', update);
    element('reset').addEventListener('click', () => {
        resetView();
        redraw();
    });

    // ---- time: one slider for every path (each spans 0…1), play, step, speed ----
    const slider = element('time');
    let time = Math.min(1, Math.max(0, parseFloat(options.get('t') || '0') || 0));
    let playing = false;
    let lastTick = null;

    function frameIndex(path, t) {
        return Math.round(t * (path.data.frames.length - 1));
    }

    // "state 3 of 7", or "between states 3 and 4" for an interpolated frame.
    function frameName(path, frame) {
        const states = path.data.stateFrames;
        const i = states.findIndex((f) => f >= frame);
        return states[i] === frame ? 'state ' + (i + 1) + ' of ' + states.length
                                   : 'between states ' + i + ' and ' + (i + 1) + ' of ' + states.length;
    }

    function formatted(value, digits) {
        return value === null ? '—' : value.toFixed(digits);
    }

    function showPanel() {
        const panel = element('state');
        if (paths.length === 0) {
            panel.style.display = 'none';
            return;
        }
        const path = paths[selected];
        const i = frameIndex(path, time);
        const state = path.data.frames[i];
        let html = '<h1></h1><div>' + frameName(path, i) + ' · clearance ' + formatted(state.clearance, 2) +
                   ' cm</div>' +
                   '<table><tr><th>section</th><th>s cm</th><th>κ 1/cm</th><th>φ rad</th><th>κ/κmax</th></tr>';
        state.skp.forEach((q, j) => {
            html += '<tr><td>' + (j + 1) + (state.withinLimits[j] ? '' : ' ⚠') + '</td><td>' + q[0].toFixed(2) +
                    '</td><td>' + q[1].toFixed(4) + '</td><td>' + q[2].toFixed(3) + '</td><td>' +
                    formatted(state.curvatureShare[j], 3) + '</td></tr>';
        });
        html += '</table><table><tr><th>section</th><th>l₁ cm</th><th>l₂ cm</th><th>l₃ cm</th></tr>';
        state.actuators.forEach((l, j) => {
            html += '<tr><td>' + (j + 1) + '</td><td>' + l[0].toFixed(2) + '</td><td>' + l[1].toFixed(2) +
                    '</td><td>' + l[2].toFixed(2) + '</td></tr>';
        });
        panel.innerHTML = html + '</table>';
        panel.querySelector('h1').textContent = path.data.label;
    }

    function showPaths() {
        for (const path of paths) {
            const frames = path.data.frames;
            const f = time * (frames.length - 1);
            const a = Math.min(Math.floor(f), frames.length - 1), b = Math.min(a + 1, frames.length - 1);
            path.arm.show(frames[a], frames[b], f - a);
            path.arm.colourBy(byClearance.checked ? frames[frameIndex(path, time)].clearance : undefined);
        }
    }

    function update() {
        slider.value = Math.round(time * 1000);
        showPaths();
        showPanel();
        redraw();
    }

    slider.addEventListener('input', () => {
        time = slider.value / 1000;
        update();
    });
    // To the selected path's next (or previous) planned state.
    function step(direction) {
        if (paths.length === 0)
            return;
        const path = paths[selected].data;
        const last = path.frames.length - 1;
        if (last < 1)
            return;
        const now = frameIndex(paths[selected], time);
        const states = direction > 0 ? path.stateFrames.filter((f) => f > now)
                                     : path.stateFrames.filter((f) => f < now).reverse();
        if (states.length > 0) {
            time = states[0] / last;
            update();
        }
    }
    element('step').addEventListener('click', () => step(1));
    element('step-back').addEventListener('click', () => step(-1));
    element('play').addEventListener('click', () => {
        playing = !playing;
        if (playing && time >= 1)
            time = 0;
        lastTick = null;
        element('play').textContent = playing ? 'pause' : 'play';
        redraw();
    });

    // ---- drawing: on demand (orbiting, playing), with the measured frame time shown ----
    let dirty = true;
    function redraw() {
        dirty = true;
    }
    controls.addEventListener('change', redraw);
    window.addEventListener('resize', () => {
        const [width, height] = drawingSize();
        camera.aspect = width / height;
        camera.updateProjectionMatrix();
        renderer.setSize(width, height);
        redraw();
    });

    const frameTimes = [];
    function frame(now) {
        requestAnimationFrame(frame);
        if (playing) {
            if (lastTick !== null)
                time = Math.min(1, time + (now - lastTick) / 1000 * element('speed').value / secondsAtOneX);
            lastTick = now;
            if (time >= 1) {
                playing = false;
                element('play').textContent = 'play';
            }
            update();
        }
        if (!dirty)
            return;
        dirty = false;
        const start = performance.now();
        renderer.render(scene, camera);
        frameTimes.push(performance.now() - start);
        probe();
        if (frameTimes.length > 60)
            frameTimes.shift();
        const mean = frameTimes.reduce((x, y) => x + y, 0) / frameTimes.length;
        element('fps').textContent = 'draw call time ' + mean.toFixed(1) + ' ms (mean of the last ' +
                                     frameTimes.length + ' frames)';
    }

    // Renders `count` frames one after the other, each waited for (a one-pixel read-back), moving the
    // camera around the target so that nothing is cached: the mean time per frame, in ms.
    function benchmark(count) {
        const gl = renderer.getContext();
        const pixel = new Uint8Array(4);
        const start = performance.now();
        for (let i = 0; i < count; ++i) {
            time = i / Math.max(1, count - 1);
            showPaths();
            camera.position.applyAxisAngle(camera.up, 0.01);
            camera.lookAt(controls.target);
            renderer.render(scene, camera);
            gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
        }
        return (performance.now() - start) / count;
    }

    // What the browser tests read, after every drawn frame: the camera's view-projection matrix (world
    // cm → clip space) and the drawing size in CSS pixels, and with #bench=N the measured frame time.
    let benchmarkMs = null;
    function probe() {
        camera.updateMatrixWorld();
        const viewProjection = new THREE.Matrix4().multiplyMatrices(camera.projectionMatrix,
                                                                    camera.matrixWorldInverse);
        element('crplan-probe').textContent = JSON.stringify({
            viewProjection: viewProjection.elements, width: drawingSize()[0], height: drawingSize()[1],
            time: time, frameMs: benchmarkMs, voxelFaces: data.obstacles.reduce((n, o) => n + (o.voxels || [])
                .reduce((m, v) => m + v.faces.reduce((f, bits) => f + faceBitCounts[bits], 0), 0), 0),
        });
    }

    resetView();
    setClip();
    const benchFrames = parseInt(options.get('bench') || '0', 10);
    if (benchFrames > 0) {
        const startTime = time;
        benchmarkMs = benchmark(benchFrames);
        console.log('crplan view: ' + benchFrames + ' frames, ' + benchmarkMs.toFixed(2) + ' ms per frame');
        resetView();
        time = startTime;
    }
    update();
    renderer.render(scene, camera);
    probe();
    requestAnimationFrame(frame);
})();
