// Loads each glTF/GLB named on the command line with three.js's GLTFLoader, in node,
// as a web page would, and prints what three.js saw: meshes, triangles, and the scene's
// bounding box in metres. Fails (exit 1) if a file does not load or a mesh is empty,
// has non-finite positions or lacks normals.
import fs from 'node:fs';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

// three.js's FileLoader reads a .gltf's data: URIs with fetch and reports progress as
// a browser would; node has fetch but no ProgressEvent.
globalThis.ProgressEvent ??= class ProgressEvent extends Event {
  constructor(type, init = {}) {
    super(type);
    Object.assign(this, init);
  }
};

function load(file) {
  const bytes = fs.readFileSync(file);
  const data = file.endsWith('.glb') ? bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength)
                                     : bytes.toString('utf8');
  return new Promise((resolve, reject) => new GLTFLoader().parse(data, '', resolve, reject));
}

let ok = true;
for (const file of process.argv.slice(2)) {
  try {
    const gltf = await load(file);
    let meshes = 0, triangles = 0;
    const problems = [];
    gltf.scene.updateMatrixWorld(true);
    gltf.scene.traverse((o) => {
      if (!o.isMesh) return;
      ++meshes;
      const g = o.geometry;
      const position = g.getAttribute('position');
      if (!position || position.count === 0) problems.push(`${o.name}: no positions`);
      else if (!Array.from(position.array).every(Number.isFinite)) problems.push(`${o.name}: non-finite positions`);
      if (!g.getAttribute('normal')) problems.push(`${o.name}: no normals`);
      triangles += (g.index ? g.index.count : position.count) / 3;
    });
    if (meshes === 0) problems.push('no meshes');
    const box = new THREE.Box3().setFromObject(gltf.scene);
    const size = box.getSize(new THREE.Vector3());
    const line = `${file}: ${meshes} meshes, ${triangles} triangles, ` +
                 `${(size.x * 1000).toFixed(1)} x ${(size.y * 1000).toFixed(1)} x ${(size.z * 1000).toFixed(1)} mm`;
    if (problems.length) {
      ok = false;
      console.log(`FAIL ${line}: ${problems.join('; ')}`);
    } else {
      console.log(`ok   ${line}`);
    }
  } catch (e) {
    ok = false;
    console.log(`FAIL ${file}: three.js could not load it: ${e && e.message ? e.message : e}`);
  }
}
process.exit(ok ? 0 : 1);
