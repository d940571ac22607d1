actor_hidden=[64, 64]
