//! The robots' own shapes in a page: each body's triangle meshes, and the kinematics that place
//! them from a frame's joint values (the page composes the poses itself, so that a frame carries
//! seven numbers per arm and not a pose per body).

use cdts_core::robot::{built_in_mesh, ArmModel, JointKind, Pose};
use serde::{Deserialize, Serialize};

/// A pose as the page takes it: `[x, y, z, w, i, j, k]`, translation (m) then unit quaternion.
pub type PoseArray = [f64; 7];

/// The identity pose.
pub const IDENTITY: PoseArray = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0];

/// A serial robot's shape: its moving joints, root first, and the meshes on its bodies.
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct RobotShape {
    /// The robot's name (the legend's).
    pub name: String,
    /// The moving joints, root first.
    pub joints: Vec<JointShape>,
    /// The meshes on the bodies.
    pub parts: Vec<MeshPart>,
}

/// A moving joint: where it sits on the previous body, and how it moves.
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct JointShape {
    /// Its frame at zero in the previous joint's frame (or the base's).
    pub placement: PoseArray,
    /// Its unit axis in its own frame.
    pub axis: [f64; 3],
    /// Translation along the axis rather than rotation about it.
    #[serde(default, skip_serializing_if = "is_false")]
    pub prismatic: bool,
}

/// One mesh on one body.
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct MeshPart {
    /// The joint whose frame carries it (0-based); `None` for the base.
    pub joint: Option<usize>,
    /// The mesh's file name, as the robot's URDF gives it: the page takes its triangles from
    /// the view's [`Mesh`] of that name, which [`crate::page_of_view`] reads when it writes the
    /// page (result files name their meshes and do not carry them).
    pub mesh: String,
    /// The mesh's scale along its own axes.
    pub scale: [f64; 3],
    /// The mesh's frame in the carrying frame.
    pub placement: PoseArray,
}

/// A triangle mesh: vertex coordinates in units of 0.1 mm (whole numbers keep pages small), and
/// three vertex indices per triangle.
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct Mesh {
    /// Its name (the file it came from).
    pub name: String,
    /// `x, y, z` of each vertex, in 0.1 mm.
    pub positions: Vec<i32>,
    /// Three indices into the vertices per triangle.
    pub triangles: Vec<u32>,
}

/// Where a scene's arm stands and which robot it is.
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct ArmPlacement {
    /// Which of the view's robots.
    pub robot: usize,
    /// Its base's pose in the world.
    pub base: PoseArray,
}

fn is_false(x: &bool) -> bool {
    !*x
}

/// Coordinates per mesh unit: 0.1 mm.
const UNITS_PER_METRE: f64 = 1e4;

impl Mesh {
    /// A mesh from STL (binary or ASCII) in metres; coincident vertices merged. `None` for bytes
    /// that are not STL, and for a mesh with a coordinate beyond ±100 m or a triangle that names
    /// a missing vertex.
    pub fn from_stl(name: &str, bytes: &[u8]) -> Option<Mesh> {
        let stl = stl_io::read_stl(&mut std::io::Cursor::new(bytes)).ok()?;
        let mut positions = Vec::with_capacity(3 * stl.vertices.len());
        for v in &stl.vertices {
            for x in v.0 {
                let units = (f64::from(x) * UNITS_PER_METRE).round();
                (units.abs() <= 1e6).then_some(())?;
                positions.push(units as i32);
            }
        }
        let n = stl.vertices.len();
        let mut triangles = Vec::with_capacity(3 * stl.faces.len());
        for f in &stl.faces {
            for &k in &f.vertices {
                triangles.push(u32::try_from(k).ok().filter(|_| k < n)?);
            }
        }
        Some(Mesh { name: name.into(), positions, triangles })
    }

    /// Number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.triangles.len() / 3
    }

    /// Why this mesh cannot be drawn, if it cannot: coordinates not in threes, indices not in
    /// threes, or an index past the last vertex.
    pub fn check(&self) -> Result<(), String> {
        let vertices = self.positions.len() / 3;
        if !self.positions.len().is_multiple_of(3) || !self.triangles.len().is_multiple_of(3) {
            return Err(format!("mesh {:?}: coordinates or indices not in threes", self.name));
        }
        match self.triangles.iter().find(|&&k| k as usize >= vertices) {
            Some(k) => Err(format!("mesh {:?}: index {k} past its {vertices} vertices", self.name)),
            None => Ok(()),
        }
    }
}

/// Why `pose` cannot place anything, if it cannot: a non-finite number or a quaternion far from
/// unit length.
pub fn check_pose(pose: &PoseArray) -> Result<(), String> {
    let norm = pose[3..].iter().map(|x| x * x).sum::<f64>().sqrt();
    if !pose.iter().all(|x| x.is_finite()) || (norm - 1.0).abs() > 1e-3 {
        return Err(format!("the pose {pose:?} is not a translation and a unit quaternion"));
    }
    Ok(())
}

/// `pose` as the page takes it.
pub fn pose_array(pose: &Pose) -> PoseArray {
    let (t, r) = (pose.translation, pose.rotation.quaternion());
    [t.x, t.y, t.z, r.w, r.i, r.j, r.k]
}

/// The shape of `model` as the pages draw it, named `name`: its moving joints, and the meshes
/// of its URDF's visuals on its bodies (re-expressed there, fixed links merged).
pub fn robot_shape(name: &str, model: &ArmModel) -> RobotShape {
    let joints = model
        .joints
        .iter()
        .map(|j| JointShape {
            placement: pose_array(&j.placement),
            axis: [j.axis.x, j.axis.y, j.axis.z],
            prismatic: j.kind == JointKind::Prismatic,
        })
        .collect();
    let parts = model
        .visuals
        .iter()
        .map(|v| MeshPart {
            joint: v.joint,
            mesh: v.filename.clone(),
            scale: v.scale,
            placement: pose_array(&v.placement),
        })
        .collect();
    RobotShape { name: name.into(), joints, parts }
}

/// The built-in meshes (the Panda's, `cdts_core::robot::built_in_mesh`) by file name, as
/// [`crate::View::with_meshes`] reads them.
pub fn built_in_meshes(name: &str) -> Option<Vec<u8>> {
    built_in_mesh(name).map(<[u8]>::to_vec)
}

impl RobotShape {
    /// Why this robot cannot be drawn, if it cannot: a bad pose, axis or scale, a part on a joint
    /// it does not have.
    pub fn check(&self) -> Result<(), String> {
        for (k, j) in self.joints.iter().enumerate() {
            check_pose(&j.placement).map_err(|e| format!("joint {k}: {e}"))?;
            let norm = j.axis.iter().map(|x| x * x).sum::<f64>().sqrt();
            if (norm - 1.0).abs() >= 1e-6 || !norm.is_finite() {
                return Err(format!("joint {k}: the axis {:?} is not a unit vector", j.axis));
            }
        }
        for (k, p) in self.parts.iter().enumerate() {
            check_pose(&p.placement).map_err(|e| format!("part {k}: {e}"))?;
            if p.joint.is_some_and(|j| j >= self.joints.len()) {
                return Err(format!("part {k}: joint {:?} does not exist", p.joint));
            }
            if !p.scale.iter().all(|x| x.is_finite() && *x > 0.0) {
                return Err(format!("part {k}: the scale {:?} is not positive and finite", p.scale));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A binary STL of one triangle, its third corner `z` up.
    fn one_triangle(z: f32) -> Vec<u8> {
        let mut bytes = vec![0u8; 80];
        bytes.extend(1u32.to_le_bytes());
        let floats = [0.0f32, 0.0, 1.0, 0.0, 0.0, 0.0, 0.1, 0.0, 0.0, 0.0, 0.2, z];
        floats.iter().for_each(|x| bytes.extend(x.to_le_bytes()));
        bytes.extend([0u8; 2]);
        bytes
    }

    #[test]
    fn an_stl_becomes_a_mesh_in_tenths_of_millimetres() {
        let mesh = Mesh::from_stl("t", &one_triangle(100.0)).unwrap();
        assert_eq!(mesh.positions, [0, 0, 0, 1000, 0, 0, 0, 2000, 1_000_000]);
        assert_eq!(mesh.triangles, [0, 1, 2]);
        assert!(mesh.check().is_ok());
        assert!(Mesh::from_stl("t", b"not an stl").is_none());
        assert!(Mesh::from_stl("t", &one_triangle(1e3)).is_none(), "beyond 100 m");
        let broken = Mesh { triangles: vec![0, 1, 3], ..mesh };
        assert!(broken.check().is_err());
    }

    #[test]
    fn robots_that_cannot_be_drawn_are_refused() {
        let joint = JointShape { placement: IDENTITY, axis: [0.0, 0.0, 1.0], prismatic: false };
        let part = MeshPart { joint: Some(0), mesh: "m.stl".into(), scale: [1.0; 3], placement: IDENTITY };
        let robot = RobotShape { name: "r".into(), joints: vec![joint.clone()], parts: vec![part.clone()] };
        assert!(robot.check().is_ok());
        let far = RobotShape { parts: vec![MeshPart { joint: Some(1), ..part.clone() }], ..robot.clone() };
        assert!(far.check().is_err(), "a missing joint");
        let flat = RobotShape { parts: vec![MeshPart { scale: [1.0, 0.0, 1.0], ..part }], ..robot.clone() };
        assert!(flat.check().is_err(), "a zero scale");
        let tilted = JointShape { axis: [0.0, 1.0, 1.0], ..joint.clone() };
        assert!(RobotShape { joints: vec![tilted], ..robot.clone() }.check().is_err());
        let unnormalized = JointShape { placement: [0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0], ..joint };
        assert!(RobotShape { joints: vec![unnormalized], ..robot }.check().is_err());
    }
}
