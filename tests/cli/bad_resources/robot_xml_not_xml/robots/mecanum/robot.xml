robot.xml is where the MJCF goes
