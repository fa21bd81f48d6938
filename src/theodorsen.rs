//! Theodorsen's function C(k) and the Bessel functions it needs (to be written).
