# dynamics: orbit, Earth rotation, attitude kinematics, rigid body (filled in by the closed-loop work)
