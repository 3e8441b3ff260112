# The four papers bioswim reproduces, by the file name that studies cite (`paper:`; ../shared/seeds/ has the texts).
# Their texts there give no authors, venue or year (checked: only the references carry years), so none is recorded.
000_6307eec33eeb28bd.txt:
  short: beaver pitch  # how `bioswim list` names it
  title: Deep reinforcement learning-based pitch attitude control of a beaver-like underwater robot
001_13bf22cc4fc1e7fe.txt:
  short: fish speed
  title: Learning to maximize the swimming speed with deep Reinforcement Learning
002_c1c7387fa6a9a991.txt:
  short: amphibious hexapod
  title: "An amphibious hexapod bionic robot: PPO gaits on rugged terrain, LOS and PID in water"  # bioswim's: the text has no title
003_5119046a8cc17f2c.txt:
  short: µBot gaits
  title: Design and Experimental Learning of Swimming Gaits for a Magnetic, Modular, Undulatory Robot
