base: td3
defaults:
  elite_fraction: 0.2
