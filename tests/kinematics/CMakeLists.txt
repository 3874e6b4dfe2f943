# kinematics tests
