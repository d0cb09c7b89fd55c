// The parts of three.js that the 3-D pages use, bundled by esbuild into one classic script
// (`../src/three.bundle.js`) that defines the global `THREE`; see build.sh.
export {
  AmbientLight, ArrowHelper, BufferAttribute, BufferGeometry, Color, DirectionalLight, DoubleSide,
  Float32BufferAttribute, GridHelper, Group, Line, LineBasicMaterial, LineLoop, LineSegments, Matrix4,
  Mesh, MeshBasicMaterial, MeshLambertMaterial, Object3D, PerspectiveCamera, Quaternion, Scene,
  SphereGeometry, Vector3, WebGLRenderer, CylinderGeometry, ConeGeometry,
} from "three";
