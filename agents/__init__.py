"""Learning controllers for ``PipeRobot-v0`` with stable-baselines3: residual RL (on top of a
classical controller) and pure RL.

``agents.vec_env`` provides :class:`~agents.vec_env.PipeRobotSB3VecEnv`, an SB3 ``VecEnv`` over
the batched core, so SB3 algorithms train on N envs stepped by one kernel call. It is not
imported here, so that importing ``agents`` does not pull in torch and stable-baselines3.
"""
