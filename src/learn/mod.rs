//! A small multilayer perceptron (one hidden layer of sigmoids, softmax output, Adam), and the
//! report's Method 2: a model trained on labelled meshes and applied to new ones.

mod mlp;
mod trained_model;

pub use mlp::{Mlp, MlpOptions};
pub use trained_model::{model_features, TrainedModel};
