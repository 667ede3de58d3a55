"""Classical controllers and observers on the nominal model of ``pipe_robot_env`` (issue 3)."""
