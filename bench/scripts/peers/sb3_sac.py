"""Stable-Baselines3's SAC with BM_SacUpdate's shapes and settings, its replay buffer filled with
100k random transitions (as BM_SacUpdate's), for timing its train step
`model.train(gradient_steps, batch_size)`: sampling, the temperature's step, soft targets, the twin
critics' Adam step, the actor's step through both critics and the targets' Polyak update."""

from stable_baselines3 import SAC

from sb3_td3 import BATCH, BUFFER, RandomObservationEnv, fill_with_random_transitions


def make_model(seed: int = 0) -> SAC:
    """SB3's SAC with a 256-256 actor and twin critics, batch 256, Adam 3e-4, γ 0.99, τ 0.005,
    learned temperature (target −dim(A), α₀ = 1), on the CPU, its 100k-transition replay buffer
    full of random transitions (observations and actions uniform in [−1, 1], rewards N(0, 1),
    nothing terminated)."""
    model = SAC("MlpPolicy", RandomObservationEnv(), learning_rate=3e-4, buffer_size=BUFFER, learning_starts=0,
                batch_size=BATCH, tau=0.005, gamma=0.99, ent_coef="auto", policy_kwargs={"net_arch": [256, 256]},
                device="cpu", seed=seed)
    fill_with_random_transitions(model, seed)
    return model
