//! A small multilayer perceptron: one hidden layer of sigmoids, softmax output, Adam.

mod mlp;

pub use mlp::{Mlp, MlpOptions};
