/**
 * inbetween/engine: the interpolation engine, pure TypeScript (gl-matrix only).
 * Curves through or near key points, arc length by the chapter's six methods, and speed
 * control along a path: p = P(U(S(t))); orientation and rotation; deformers; path tools.
 */
export { InvalidInputError } from './errors';
export type { InvalidInputCode, InvalidInputDetails } from './errors';
export type { Vec3Like } from './validate';

export { createCurve, CURVE_KINDS } from './curves/index';
export { CURVE_DESCRIPTORS, curveDescriptor } from './curves/descriptors';
export type { CurveDescriptor } from './curves/descriptors';
export type {
  Curve, CurveKind, CurveSpec, CatmullRomParameterization,
  PolylineSpec, LagrangeSpec, HermiteSpec, CatmullRomSpec, BlendedParabolasSpec,
  BezierSpec, BSplineSpec, KochanekBartelsSpec, FourPointSpec,
} from './curves/index';

export { arcLength, ARC_LENGTH_METHODS, defaultTolerance } from './arclength/methods';
export type { ArcLengthMethod, ArcLengthOptions } from './arclength/methods';
export { parameterizeByArcLength } from './arclength/parameterize';
export type { ArcLengthParameterization, ParameterizeOptions } from './arclength/parameterize';
export { gaussLegendre, MAX_GAUSS_ORDER } from './arclength/gaussLegendre';
export type { GaussLegendreRule } from './arclength/gaussLegendre';

export {
  easeLinear, easeSine, easeSinePiecewise, easeCubic, easeConstantAcceleration,
  easeReverse, easeInOut, speedCurve,
} from './speed/ease';
export type { Ease, SpeedCurve } from './speed/ease';
export { distanceTimeCurve } from './speed/distanceTime';
export type { DistanceTimeOptions } from './speed/distanceTime';
export type { InteriorSlopes } from './speed/monotoneCubic';
export { distanceKeysFromEase } from './speed/keysFromEase';
export type { EaseDistanceKeys, KeysFromEaseOptions } from './speed/keysFromEase';
export { velocityTimeCurve } from './speed/velocityTime';
export { createPathMotion } from './speed/pathMotion';
export type { PathMotion, PathMotionOptions } from './speed/pathMotion';

// rotation: quaternions [x, y, z, w] on gl-matrix's layout
export { slerp, nlerp } from './rotation/slerp';
export { bisect, double } from './rotation/operators';
export {
  conjugate as quatConjugate, dot as quatDot, exp as quatExp, log as quatLog, multiply as quatMultiply,
  normalizeQuat, rotateVector, rotationAngle, sphereAngle,
} from './rotation/quaternion';
export type { QuatLike } from './rotation/quaternion';
export { createQuaternionSpline, QUATERNION_METHODS } from './rotation/quaternionSpline';
export type { QuaternionMethod, QuaternionSpline } from './rotation/quaternionSpline';
export { parameterizeByAngle } from './rotation/angularParameterization';
export type { AngleParameterization } from './rotation/angularParameterization';
export { createRotationMotion, createKeyedRotation } from './rotation/rotationMotion';
export { createEulerSpline, eulerNear } from './rotation/eulerSpline';
export type { EulerSpline } from './rotation/eulerSpline';
export type { OrientationCurve } from './rotation/orientationCurve';
export type { RotationMotion } from './rotation/rotationMotion';
export {
  EULER_ORDERS, quatFromEuler, eulerFromQuat, quatFromAxisAngle, axisAngleFromQuat, mat3FromQuat, quatFromMat3, quatFromForwardUp,
} from './rotation/conversions';
export type { EulerOrder } from './rotation/conversions';

// orientation along a path: frames (Frenet, rotation-minimizing, world up, incremental up),
// center of interest, banking, and the camera's world matrix as gluLookAt builds it
export { computeFrames, createFrameField, FRAME_METHODS } from './orientation/frames';
export type { FrameMethod, FrameOptions, Frames, FrameField, FrameFieldOptions } from './orientation/frames';
export { computeBankAngles } from './orientation/banking';
export type { BankOptions } from './orientation/banking';
export { LOOK_AT_KINDS } from './orientation/centerOfInterest';
export type { LookAt, LookAtKind } from './orientation/centerOfInterest';
export { createCameraPath } from './orientation/cameraPath';
export type { CameraPath, CameraPathOptions } from './orientation/cameraPath';

// deform: warp, 2D grid, polyline (skeleton) bending, global deformations (Barr), one
// Deformer interface over all of them; meshes in three.js BufferGeometry's layout
export { requireMesh, vertexNormals } from './mesh';
export type { TriangleMesh } from './mesh';
export { attenuation, edgeDistances, warpVertices, createWarp } from './deform/warp';
export type { Warp, WarpOptions } from './deform/warp';
export { createGrid2D, deformByGrid2D } from './deform/grid2D';
export type { Grid2D, Grid2DOptions } from './deform/grid2D';
export { bindToPolyline, deformByPolyline } from './deform/polyline';
export type { PolylineBinding } from './deform/polyline';
export { createGlobalDeformation, GLOBAL_DEFORMATION_KINDS } from './deform/global';
export type { GlobalDeformation, GlobalDeformer } from './deform/global';
export { applyStack, grid2DDeformer, polylineDeformer, warpDeformer } from './deform/deformer';
export type { Deformer } from './deform/deformer';

// deform/ffd: free-form deformation (Sederberg and Parry): lattices of any degree 1..16 on
// skew axes, the trivariate Bernstein sum, cylindrical lattices, joined (C0 / C1) and
// hierarchical lattices, keyed lattices and objects moving through one, the exo-muscular hinge
export { bernsteinWeights, bernsteinDerivatives, MAX_DEGREE } from './deform/ffd/bernstein';
export { createLattice, registerPoints, isInside, MIN_DIVISIONS, MAX_DIVISIONS } from './deform/ffd/lattice';
export type { Lattice, LatticeOptions } from './deform/ffd/lattice';
export { deformPoints, createFfd, ffdJacobian } from './deform/ffd/ffd';
export type { Ffd } from './deform/ffd/ffd';
export { createCylindricalLattice, createCylindricalFfd, MIN_ANGULAR, MAX_ANGULAR } from './deform/ffd/cylindrical';
export type { CylindricalLattice, CylindricalLatticeOptions } from './deform/ffd/cylindrical';
export { ffdDeformer, cylindricalFfdDeformer } from './deform/ffd/deformers';
export { joinLattices, LATTICE_FACES } from './deform/ffd/joined';
export type { LatticeJoin, LatticeFace, JoinContinuity, JoinOptions } from './deform/ffd/joined';
export { createFfdHierarchy } from './deform/ffd/hierarchy';
export type { FfdHierarchy, FfdHierarchyNode } from './deform/ffd/hierarchy';
export { createKeyedLattice, createLatticeTraversal } from './deform/ffd/animated';
export type { KeyedLattice, KeyedPoint, Vec3Source, LatticeTraversal, LatticeTraversalOptions } from './deform/ffd/animated';
export { createHinge } from './deform/ffd/hinge';
export type { Hinge, HingeOptions } from './deform/ffd/hinge';

// keyframes: avars, a value keyed over time with Blender's F-curve conventions
export { createTrack } from './keyframes/track';
export type { Track } from './keyframes/track';
export { KEY_INTERPOLATIONS, HANDLE_TYPES } from './keyframes/keys';
export type { KeyInterpolation, HandleType, ScalarKey, ResolvedKey, Handle } from './keyframes/keys';
export { createVec3Track } from './keyframes/vec3Track';
export type { Vec3Track, Vec3Key, Vec3Handle } from './keyframes/vec3Track';
export { createShapeKeys } from './keyframes/shapeKeys';
export type { ShapeKeys, ShapeKey, ShapeKeysOptions, ShapeTemporal, ShapeClosedStart, ShapeKeyCurve } from './keyframes/shapeKeys';
export { trackToGltfSampler, tracksToCsv } from './keyframes/export';
export type { GltfSampler, CsvColumn } from './keyframes/export';

// paths: digitized paths smoothed (averaging, the cubic estimate, convolution by exact area
// weights) and fitted to a few keys; paths across a surface and downhill on it
export { smoothAverage, smoothAverageFlat } from './paths/average';
export type { SmoothAverageOptions } from './paths/average';
export { smoothCubic, smoothCubicFlat } from './paths/cubic';
export type { SmoothCubicOptions, CubicEnds } from './paths/cubic';
export {
  smoothConvolution, smoothPathByConvolution, smoothPathByConvolutionFlat, areaWeight, CONVOLUTION_KERNELS,
} from './paths/convolution';
export type { ConvolutionKernel, ConvolutionOptions } from './paths/convolution';
export { erf, erfc } from './paths/erf';
export { fitPathKeys, PATH_FIT_KINDS } from './paths/fit';
export type { FitPathKeysOptions, PathKeyFit, PathFitKind } from './paths/fit';
export { createMeshAdjacency } from './paths/adjacency';
export type { MeshAdjacency } from './paths/adjacency';
export { surfacePath } from './paths/surfacePath';
export type { SurfacePathOptions } from './paths/surfacePath';
export { downhillPath } from './paths/downhill';
export type { DownhillOptions } from './paths/downhill';

// shape: 3D shape interpolation (the chapter's matching topology, blend shapes, radial and
// axial resampling to one topology, Kent-Carlson-Parent's merge on the sphere, recursive sheets)
export { interpolateVertices, blendShapes } from './shape/blend';
export { radialResample, uvSphereDirection, uvSphereIndices, MAX_RADIAL_DIVISIONS } from './shape/radial';
export type { RadialOptions } from './shape/radial';
export { findKernelPoint, kernelMargin } from './shape/kernel';
export { axialResample, axialFrames, tubeIndices, MAX_AXIAL_DIVISIONS } from './shape/axial';
export type { AxialOptions } from './shape/axial';
export { mergeOnSphere, sphericalCorrespondence } from './shape/spherical';
export type { SphericalOptions, SphericalMerge } from './shape/spherical';
export { sphericalEmbedding } from './shape/sphereEmbed';
export type { SphericalEmbeddingOptions } from './shape/sphereEmbed';
export { mergeBySheets, sheetsCorrespondence } from './shape/sheets';
export type { SheetsOptions, SheetsMerge } from './shape/sheets';
export { matchBoundaryCounts } from './shape/boundaryMatch';
export { createShapeSequence, shapeSequenceAt } from './shape/sequence';
export type { ShapeSequence, ShapeSequenceOptions } from './shape/sequence';

// images and morphing: RGBA Float32 images (pixel centres at half integers), Smythe's two-pass
// mesh warp, Beier and Neely's feature lines, and the morph of two images
export { createImage, requireImage, requireOutImage, sampleBilinear, MAX_IMAGE_SIDE } from './image';
export type { Image2D } from './image';
export { featureSourcePoint, warpImageByFeatures, requireFeatureLines, requireFeatureOptions, packSourceLines, packTargetLines } from './morph/features';
export type { FeatureLine, FeatureOptions } from './morph/features';
export { warpImageByMesh, requireMeshGrid, requireGridSize, uniformMeshGrid, meshPassCrossings } from './morph/mesh';
export { meshSourcePoints } from './morph/meshMap';
export { morphImages, interpolateGrid, interpolateLines } from './morph/morph';
export type { MorphSetup, MeshMorphSetup, FeatureMorphSetup, MorphOptions } from './morph/morph';
export { gridAtTime } from './morph/sequence';
export type { KeyedGrid } from './morph/sequence';
