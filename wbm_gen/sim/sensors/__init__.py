"""What a robot senses: the whitelisting simulator view it reads through, its proprioception, perception of the bricks, cameras."""
