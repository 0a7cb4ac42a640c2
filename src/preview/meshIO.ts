import * as THREE from 'three';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { OBJLoader } from 'three/examples/jsm/loaders/OBJLoader.js';
import { mergeVertices } from 'three/examples/jsm/utils/BufferGeometryUtils.js';

/** A mesh as the project keeps it: 3 numbers a vertex, 3 indices a triangle. */
export interface MeshArrays {
  readonly positions: Float64Array;
  readonly indices: Uint32Array;
}

/** Why a file is not a mesh this editor can take, in words (the message is the whole sentence's end). */
export class MeshFileError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'MeshFileError';
  }
}

/** The node name of the mesh in exported files. */
export const MESH_NODE = 'DeformedMesh';

/**
 * How many vertices a file will give, counted before it is parsed (a 1-million-vertex OBJ
 * would stall the tab in the loader): an OBJ's `v` lines, a glTF's POSITION accessors.
 * Null when the count cannot be read cheaply.
 */
export function countVertices(name: string, bytes: Uint8Array): number | null {
  if (/\.obj$/i.test(name)) {
    let count = 0;
    // "\nv " (or "v " at the very start): a vertex line; vt and vn lines do not count
    for (let i = 0; i + 1 < bytes.length; i++) {
      if (bytes[i] === 0x76 && (bytes[i + 1] === 0x20 || bytes[i + 1] === 0x09) && (i === 0 || bytes[i - 1] === 0x0a)) count++;
    }
    return count;
  }
  const json = gltfJson(name, bytes);
  if (!json) return null;
  const accessors = (json.accessors ?? []) as Array<{ count?: number }>;
  let count = 0;
  for (const mesh of (json.meshes ?? []) as Array<{ primitives?: Array<{ attributes?: { POSITION?: number } }> }>) {
    for (const primitive of mesh.primitives ?? []) {
      const index = primitive.attributes?.POSITION;
      if (index !== undefined) count += accessors[index]?.count ?? 0;
    }
  }
  return count;
}

/** A glTF's JSON part: the whole .gltf file, or the first chunk of a .glb. */
function gltfJson(name: string, bytes: Uint8Array): Record<string, unknown> | null {
  try {
    if (/\.glb$/i.test(name)) {
      const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
      if (bytes.length < 20 || view.getUint32(0, true) !== 0x46546c67) return null;
      const length = view.getUint32(12, true);
      return JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + length))) as Record<string, unknown>;
    }
    if (/\.gltf$/i.test(name)) return JSON.parse(new TextDecoder().decode(bytes)) as Record<string, unknown>;
  } catch {
    return null;
  }
  return null;
}

/**
 * The triangles of an OBJ or glTF file as one mesh (every mesh in it, in world space, its
 * vertices welded where they coincide so a warp can walk across them), read by three's
 * loaders. Refused in words: a file of another kind, one with no triangles, one too large.
 */
export async function readMeshFile(name: string, bytes: Uint8Array, maxVertices: number): Promise<MeshArrays> {
  const counted = countVertices(name, bytes);
  if (counted !== null && counted > maxVertices) {
    throw new MeshFileError(`has ${counted.toLocaleString('en-US')} vertices; this editor deforms meshes of up to ${maxVertices.toLocaleString('en-US')} live. Decimate it first (Blender: Decimate modifier)`);
  }
  let root: THREE.Object3D;
  if (/\.obj$/i.test(name)) {
    root = new OBJLoader().parse(new TextDecoder().decode(bytes));
  } else if (/\.(gltf|glb)$/i.test(name)) {
    const copy = bytes.slice().buffer;
    try {
      root = (await new GLTFLoader().parseAsync(/\.glb$/i.test(name) ? copy : new TextDecoder().decode(bytes), '')).scene;
    } catch (error) {
      throw new MeshFileError(`could not be read as glTF (${error instanceof Error ? error.message : String(error)})`);
    }
  } else {
    throw new MeshFileError('is not an OBJ or glTF file (.obj, .gltf, .glb)');
  }
  root.updateMatrixWorld(true);
  const parts: THREE.BufferGeometry[] = [];
  root.traverse((node) => {
    const mesh = node as THREE.Mesh;
    if (!mesh.isMesh || !mesh.geometry?.getAttribute('position')) return;
    // points and lines have no triangles
    if ((mesh as unknown as { isPoints?: boolean }).isPoints || (mesh as unknown as { isLine?: boolean }).isLine) return;
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', mesh.geometry.getAttribute('position').clone());
    if (mesh.geometry.index) geometry.setIndex(mesh.geometry.index.clone());
    geometry.applyMatrix4(mesh.matrixWorld);
    parts.push(geometry);
  });
  const positions: number[] = [];
  const indices: number[] = [];
  for (const part of parts) {
    const welded = mergeVertices(part, 1e-6);
    const p = welded.getAttribute('position');
    const offset = positions.length / 3;
    for (let i = 0; i < p.count; i++) positions.push(p.getX(i), p.getY(i), p.getZ(i));
    const index = welded.index!;
    for (let i = 0; i < index.count; i++) indices.push(offset + index.getX(i));
  }
  if (indices.length < 3) throw new MeshFileError('has no triangle mesh in it');
  if (positions.length / 3 > maxVertices) {
    throw new MeshFileError(`has ${(positions.length / 3).toLocaleString('en-US')} vertices; this editor deforms meshes of up to ${maxVertices.toLocaleString('en-US')} live`);
  }
  if (!positions.every(Number.isFinite)) throw new MeshFileError('has vertices that are not finite numbers');
  return { positions: Float64Array.from(positions), indices: Uint32Array.from(indices) };
}

/** The deformed mesh as a glTF 2.0 file (JSON, buffers embedded), positions and normals. */
export async function meshGltf(positions: Float64Array, normals: Float64Array, indices: Uint32Array): Promise<string> {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(Float32Array.from(positions), 3));
  geometry.setAttribute('normal', new THREE.BufferAttribute(Float32Array.from(normals), 3));
  geometry.setIndex(new THREE.BufferAttribute(Uint32Array.from(indices), 1));
  const mesh = new THREE.Mesh(geometry, new THREE.MeshStandardMaterial({ color: 0xc9b28f }));
  mesh.name = MESH_NODE;
  const scene = new THREE.Scene();
  scene.add(mesh);
  const result = await new GLTFExporter().parseAsync(scene, { binary: false });
  return JSON.stringify(result);
}

/** What a three.js app reads from an exported mesh file: its arrays, with three's GLTFLoader. */
export async function loadMeshGltf(text: string): Promise<{ positions: Float32Array; normals: Float32Array | null; indices: ArrayLike<number> }> {
  const gltf = await new GLTFLoader().parseAsync(text, '');
  let found: THREE.Mesh | null = null;
  gltf.scene.traverse((node) => {
    if (!found && (node as THREE.Mesh).isMesh) found = node as THREE.Mesh;
  });
  if (!found) throw new Error('the file has no mesh');
  const geometry = (found as THREE.Mesh).geometry;
  return {
    positions: geometry.getAttribute('position').array as Float32Array,
    normals: (geometry.getAttribute('normal')?.array as Float32Array | undefined) ?? null,
    indices: geometry.index?.array ?? [],
  };
}
