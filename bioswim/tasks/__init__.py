"""Tasks: Gymnasium environments (observation, action, reward, termination) on top of a robot."""
