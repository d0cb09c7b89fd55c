"""Type stubs of the cdts extension (cdts._cdts)."""

from typing import Any, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str
#: The built-in Panda's URDF (the model behind ``DualArm.panda``, ``Chain.panda``, ``Dynamics.panda``).
PANDA_URDF: str

from . import cga as cga, dq as dq, episodes as episodes, mujoco_scene as mujoco_scene, pga as pga
from .cooperative import CooperativeArms as CooperativeArms

ArrayLike = Union[npt.NDArray[np.float64], Sequence[float]]
# A pose: a 4 x 4 homogeneous matrix, a pinocchio.SE3, or (translation, quaternion) in the call's
# quaternion_order ("wxyz" or "xyzw").
Base = Union[npt.NDArray[np.float64], Any, Tuple[ArrayLike, ArrayLike]]

class Result:
    """A CDTS evaluation: numpy float64 arrays as attributes (a leading N axis for a batch)."""
    M1: npt.NDArray[np.float64]
    M2: npt.NDArray[np.float64]
    Mr: npt.NDArray[np.float64]
    Ma: npt.NDArray[np.float64]
    J1: npt.NDArray[np.float64]
    J2: npt.NDArray[np.float64]
    Jr: npt.NDArray[np.float64]
    Ja: npt.NDArray[np.float64]
    T1: npt.NDArray[np.float64]
    T2: npt.NDArray[np.float64]
    Tr: npt.NDArray[np.float64]
    Ta: npt.NDArray[np.float64]
    pointpair: npt.NDArray[np.float64]
    pointpair_jacobian: npt.NDArray[np.float64]
    # With `evaluate(q, dq)`: the Jacobians' time derivatives along dq.
    J1_dot: npt.NDArray[np.float64]
    J2_dot: npt.NDArray[np.float64]
    Jr_dot: npt.NDArray[np.float64]
    Ja_dot: npt.NDArray[np.float64]
    pointpair_jacobian_dot: npt.NDArray[np.float64]
    # With `evaluate(q, frame=...)`: the twist Jacobians of Mr and Ma (6, 2n), rows [v; ω].
    Jr_twist: npt.NDArray[np.float64]
    Ja_twist: npt.NDArray[np.float64]
    def __getitem__(self, name: str) -> npt.NDArray[np.float64]: ...
    def keys(self) -> list[str]: ...
    def to_dict(self) -> dict[str, npt.NDArray[np.float64]]: ...

class DualArm:
    def __init__(
        self, chain1: "Chain", chain2: "Chain", log: str = "decoupled", locked: Optional[Mapping[str, float]] = None
    ) -> None: ...
    @staticmethod
    def panda(
        algebra: str = "cga",
        log: str = "decoupled",
        backend: str = "native",
        ee_frame: str = "panda_hand_tcp",
        bases: Optional[Sequence[Base]] = None,
        quaternion_order: str = "wxyz",
    ) -> "DualArm": ...
    @staticmethod
    def from_urdf(
        path: str,
        ee_frame: str,
        bases: Sequence[Base],
        algebra: str = "cga",
        log: str = "decoupled",
        backend: str = "native",
        quaternion_order: str = "wxyz",
    ) -> "DualArm": ...
    @property
    def joint_names(self) -> list[str]: ...
    @property
    def locked_joints(self) -> dict[str, float]: ...
    @property
    def algebra(self) -> str: ...
    @property
    def log(self) -> str: ...
    @property
    def backend(self) -> str: ...
    @property
    def dof(self) -> int: ...
    @property
    def motor_basis(self) -> list[str]: ...
    @property
    def generator_scale(self) -> float: ...
    def evaluate(self, q: ArrayLike, dq: Optional[ArrayLike] = None, frame: Optional[str] = None) -> Result: ...
    def distance(self, q: ArrayLike, a: dict, b: dict) -> Tuple[float, str, npt.NDArray[np.float64]]: ...
    def evaluate_batch(self, configurations: npt.NDArray[np.float64], out: Optional[Result] = None) -> Result: ...

class Chain:
    @staticmethod
    def panda(
        ee_frame: str = "panda_hand_tcp",
        algebra: str = "cga",
        backend: str = "native",
        base: Optional[Base] = None,
        quaternion_order: str = "wxyz",
    ) -> "Chain": ...
    @staticmethod
    def from_urdf(
        path: str,
        ee_frame: str,
        algebra: str = "cga",
        backend: str = "native",
        base: Optional[Base] = None,
        root: Optional[str] = None,
        locked: Optional[Mapping[str, float]] = None,
        quaternion_order: str = "wxyz",
    ) -> "Chain": ...
    @property
    def joint_names(self) -> list[str]: ...
    @property
    def lower(self) -> npt.NDArray[np.float64]: ...
    @property
    def upper(self) -> npt.NDArray[np.float64]: ...
    @property
    def velocity_limit(self) -> npt.NDArray[np.float64]: ...
    @property
    def effort_limit(self) -> npt.NDArray[np.float64]: ...
    @property
    def locked_joints(self) -> dict[str, float]: ...
    @property
    def ee_frame(self) -> str: ...
    @property
    def backend(self) -> str: ...
    @property
    def base(self) -> npt.NDArray[np.float64]: ...
    @property
    def dof(self) -> int: ...
    @property
    def algebra(self) -> str: ...
    @property
    def motor_basis(self) -> list[str]: ...
    def fk(self, q: ArrayLike) -> npt.NDArray[np.float64]: ...
    def fk_matrix(self, q: ArrayLike) -> npt.NDArray[np.float64]: ...
    def jacobian(self, q: ArrayLike) -> npt.NDArray[np.float64]: ...
    def geometric_jacobian(self, q: ArrayLike, frame: str = "local_world_aligned") -> npt.NDArray[np.float64]: ...
    def jacobian_derivative(self, q: ArrayLike, dq: ArrayLike) -> npt.NDArray[np.float64]: ...
    def geometric_jacobian_derivative(
        self, q: ArrayLike, dq: ArrayLike, frame: str = "local_world_aligned"
    ) -> npt.NDArray[np.float64]: ...
    def fk_batch(self, configurations: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]: ...
    def fk_matrix_batch(self, configurations: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]: ...
    def jacobian_batch(self, configurations: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]: ...
    def geometric_jacobian_batch(
        self, configurations: npt.NDArray[np.float64], frame: str = "local_world_aligned"
    ) -> npt.NDArray[np.float64]: ...

class Dynamics:
    @staticmethod
    def panda(
        ee_frame: str = "panda_hand_tcp", backend: str = "native", base: Optional[Base] = None, quaternion_order: str = "wxyz"
    ) -> "Dynamics": ...
    @staticmethod
    def from_urdf(
        path: str, ee_frame: str, backend: str = "native", base: Optional[Base] = None, quaternion_order: str = "wxyz"
    ) -> "Dynamics": ...
    @property
    def dof(self) -> int: ...
    def rnea(self, q: ArrayLike, v: ArrayLike, a: ArrayLike) -> npt.NDArray[np.float64]: ...
    def mass_matrix(self, q: ArrayLike) -> npt.NDArray[np.float64]: ...
    def gravity(self, q: ArrayLike) -> npt.NDArray[np.float64]: ...
    def aba(self, q: ArrayLike, v: ArrayLike, tau: ArrayLike) -> npt.NDArray[np.float64]: ...

class ClosedChain:
    """Two arms welded to one plate: forward dynamics with the weld wrenches."""
    @staticmethod
    def panda(
        grasps: Sequence[Base],
        plate_mass: float,
        plate_size: Optional[Sequence[float]] = None,
        plate_inertia: Optional[Sequence[Sequence[float]]] = None,
        bases: Optional[Sequence[Base]] = None,
        baumgarte: Tuple[float, float] = (0.0, 0.0),
        ee_frame: str = "panda_hand_tcp",
        backend: str = "native",
        quaternion_order: str = "wxyz",
    ) -> "ClosedChain": ...
    @staticmethod
    def from_urdf(
        path: str,
        ee_frame: str,
        bases: Sequence[Base],
        grasps: Sequence[Base],
        plate_mass: float,
        plate_size: Optional[Sequence[float]] = None,
        plate_inertia: Optional[Sequence[Sequence[float]]] = None,
        baumgarte: Tuple[float, float] = (0.0, 0.0),
        backend: str = "native",
        quaternion_order: str = "wxyz",
    ) -> "ClosedChain": ...
    @property
    def dof(self) -> int: ...
    def plate_state(self, q: ArrayLike, v: ArrayLike, arm: int = 0) -> dict[str, npt.NDArray[np.float64]]: ...
    def forward(
        self, q: ArrayLike, v: ArrayLike, tau: ArrayLike, plate: Optional[dict[str, ArrayLike]] = None
    ) -> dict[str, npt.NDArray[np.float64]]: ...

TaskList = Sequence[Union["Task", Tuple["Task", float]]]

class Task:
    """A residual with its Jacobian, built for the arm's algebra when used."""
    @staticmethod
    def reach_motor(source_name: str, motor: ArrayLike) -> "Task": ...
    @staticmethod
    def reach_pose(source_name: str, pose: Base, quaternion_order: str = "wxyz") -> "Task": ...
    @staticmethod
    def position(source_name: str, target: ArrayLike) -> "Task": ...
    @staticmethod
    def distance(distance: float) -> "Task": ...
    @staticmethod
    def point_on_plane(source_name: str, normal: ArrayLike, offset: float) -> "Task": ...
    @staticmethod
    def line_alignment(line1: Tuple[ArrayLike, ArrayLike], line2: Tuple[ArrayLike, ArrayLike]) -> "Task": ...
    @staticmethod
    def absolute_axis(axis: ArrayLike) -> "Task": ...
    @staticmethod
    def cooperative_point(point_xyz: ArrayLike) -> "Task": ...
    @staticmethod
    def point_pair_in_circle(center: ArrayLike, normal: ArrayLike, radius: float) -> "Task": ...
    @staticmethod
    def point_pair_in_sphere(center: ArrayLike, radius: float) -> "Task": ...
    @staticmethod
    def point_on_sphere(source_name: str, center: ArrayLike, radius: float) -> "Task": ...
    @staticmethod
    def joint_target(q0: ArrayLike) -> "Task": ...
    @staticmethod
    def joint_limits(lower: ArrayLike, upper: ArrayLike) -> "Task": ...

def solve(
    arm: DualArm,
    objective: TaskList,
    q0: ArrayLike,
    constraints: Optional[TaskList] = None,
    method: Optional[str] = None,
    max_iterations: int = 200,
    tolerance: float = 1e-12,
    damping: float = 1e-6,
    joint_limits: bool = True,
) -> dict: ...
def residual(arm: DualArm, tasks: TaskList, q: ArrayLike) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...

class Mpc:
    def __init__(
        self,
        arm: DualArm,
        stage: TaskList,
        terminal: Optional[TaskList] = None,
        horizon: int = 10,
        dt: float = 0.01,
        velocity_weight: float = 0.1,
        terminal_velocity_weight: float = 0.3,
        control_weight: float = 1e-3,
        bound: float = 15.0,
        iterations: int = 2,
        max_rows: Optional[int] = None,
    ) -> None: ...
    def set_tasks(self, stage: TaskList, terminal: Optional[TaskList] = None) -> None: ...
    def step(self, x: ArrayLike) -> npt.NDArray[np.float64]: ...
    @property
    def report(self) -> Optional[dict]: ...

def schema(name: str) -> str:
    """The JSON Schema of a batch interface ("eval" or "dynamics") as JSON text {"request", "response"}."""
    ...

def urdf_tree(text: str) -> dict:
    """The link tree of a URDF text, read by the Rust reader (links with inertials, joints with
    origin, axis and limits)."""
    ...

def panda_view_robot() -> str:
    """The built-in Panda's shape for a 3-D page's ``"robots"`` (JSON text): its moving joints and
    its meshes on its bodies. A scene's ``"arms"`` place it and its frames' ``"q"`` move it."""
    ...

def view_page(result_json: str) -> str:
    """The self-contained 3-D page (HTML) of a result file's JSON text (its ``"view"``)."""
    ...

class QPController:
    def __init__(
        self,
        arm: DualArm,
        gain: float = 5.0,
        damping: float = 1e-3,
        vfi_gain: float = 2.0,
        safe_distance: float = 0.02,
        influence_distance: float = 0.25,
        joint_limit_gain: float = 2.0,
        collision_avoidance: bool = True,
        monitored: Optional[Sequence[str]] = None,
        obstacles: Optional[Sequence[dict]] = None,
        radius: Optional[float] = None,
        method: str = "clarabel",
    ) -> None: ...
    @property
    def pairs(self) -> List[Tuple[str, str]]: ...
    def step(self, q: ArrayLike, tasks: TaskList, equalities: Optional[TaskList] = None) -> dict: ...

def solve_qp(
    H: ArrayLike,
    f: ArrayLike,
    A: Optional[ArrayLike] = None,
    b: Optional[ArrayLike] = None,
    Aeq: Optional[ArrayLike] = None,
    beq: Optional[ArrayLike] = None,
    lower: Optional[ArrayLike] = None,
    upper: Optional[ArrayLike] = None,
    method: str = "clarabel",
) -> Tuple[npt.NDArray[np.float64], str]: ...
