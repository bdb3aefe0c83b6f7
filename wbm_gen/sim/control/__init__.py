"""Control: the arm's and the hand's 20 Hz delta-pose controllers, the motion commands, and the one motion driver that turns an executor's commands into actions."""
