"""A stand-in for the Gymnasium package, for testing tools/gym-plant on a
machine without it: the part of Gymnasium's API the script uses (make,
reset, step, the spaces and the spec) and CartPole-v1 by the rules of
gymnasium/envs/classic_control/cartpole.py, in Python floats, its
observations rounded to float32 as Gymnasium's are. Not Gymnasium: its
random streams are Python's."""
import math
import random
import struct


def _f32(v):
    return struct.unpack("f", struct.pack("f", v))[0]


class _Box:
    def __init__(self, low, high):
        self.low, self.high, self.shape = low, high, (len(low),)


class _Discrete:
    def __init__(self, n):
        self.n, self._rng = n, random.Random(0)

    def seed(self, seed):
        self._rng.seed(seed)

    def sample(self):
        return self._rng.randrange(self.n)


class _Spec:
    def __init__(self, env_id, max_episode_steps, reward_threshold):
        self.id, self.max_episode_steps, self.reward_threshold = env_id, max_episode_steps, reward_threshold


class _CartPole:
    x_threshold, theta_threshold = 2.4, 12 * 2 * math.pi / 360

    def __init__(self):
        inf = float("inf")
        high = [_f32(self.x_threshold * 2), inf, _f32(self.theta_threshold * 2), inf]
        self.observation_space = _Box([-v for v in high], high)
        self.action_space = _Discrete(2)
        self.spec = _Spec("CartPole-v1", 500, 475.0)
        self.reward_range = (-inf, inf)
        self._rng, self._state, self._t = random.Random(0), None, 0

    def reset(self, seed=None):
        if seed is not None:
            self._rng.seed(seed)
        self._state = [self._rng.uniform(-0.05, 0.05) for _ in range(4)]
        self._t = 0
        return [_f32(v) for v in self._state], {}

    def step(self, action):
        x, x_dot, theta, theta_dot = self._state
        force = 10.0 if action == 1 else -10.0
        cos, sin = math.cos(theta), math.sin(theta)
        temp = (force + 0.05 * theta_dot**2 * sin) / 1.1
        theta_acc = (9.8 * sin - cos * temp) / (0.5 * (4.0 / 3.0 - 0.1 * cos**2 / 1.1))
        x_acc = temp - 0.05 * theta_acc * cos / 1.1
        x, x_dot = x + 0.02 * x_dot, x_dot + 0.02 * x_acc
        theta, theta_dot = theta + 0.02 * theta_dot, theta_dot + 0.02 * theta_acc
        self._state = [x, x_dot, theta, theta_dot]
        self._t += 1
        terminated = abs(x) > self.x_threshold or abs(theta) > self.theta_threshold
        truncated = not terminated and self._t >= self.spec.max_episode_steps
        return [_f32(v) for v in self._state], 1.0, terminated, truncated, {}


def make(env_id):
    if env_id != "CartPole-v1":
        raise ValueError("the stand-in has CartPole-v1 only")
    return _CartPole()
