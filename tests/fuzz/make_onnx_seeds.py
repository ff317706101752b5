#!/usr/bin/python3
"""Seeds for the onnx fuzz harness: a few tiny segmentation models in the onnx:FILE contract
(detector/models/README.md), made with the onnx package. Usage: make_onnx_seeds.py OUT_DIR"""
import sys
from pathlib import Path

import numpy as np
import onnx
from onnx import TensorProto, helper, numpy_helper


def model(name, nodes, inits, in_shape, out_shape, metadata):
    graph = helper.make_graph(
        nodes, name,
        [helper.make_tensor_value_info("image", TensorProto.FLOAT, in_shape)],
        [helper.make_tensor_value_info("glass", TensorProto.FLOAT, out_shape)],
        [numpy_helper.from_array(np.asarray(v, dtype=np.float32), k) for k, v in inits.items()])
    m = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 11)],
                          producer_name="glassbot fuzz seeds")
    m.ir_version = 7
    helper.set_model_props(m, metadata)
    onnx.checker.check_model(m)
    return m.SerializeToString()


def conv(inputs, output):  # a 1x1 convolution (OpenCV 4.6 wants kernel_shape written out)
    return helper.make_node("Conv", inputs, [output], kernel_shape=[1, 1])


def main(out):
    out.mkdir(parents=True, exist_ok=True)
    w = np.full((1, 3, 1, 1), 10 / 3)
    seeds = {
        # bright is glass: a 1x1 convolution's logits, fixed 8x8 input
        "conv_logits": model("conv", [conv(["image", "w", "b"], "glass")],
                             {"w": w, "b": [-5.0]}, [1, 3, 8, 8], [1, 1, 8, 8],
                             {"threshold": "0.5", "channel_order": "RGB"}),
        # two channels as probabilities, a dynamic input sized by metadata, BGR with mean and std
        "two_channel_softmax": model(
            "softmax",
            [conv(["image", "w2"], "l"),
             helper.make_node("Softmax", ["l"], ["glass"], axis=1)],
            {"w2": np.concatenate([-w, w])}, ["batch", 3, "h", "w"], ["batch", 2, "h", "w"],
            {"input_size": "12x8", "channel_order": "BGR", "mean": "0.5,0.5,0.5",
             "std": "0.25,0.25,0.25", "output": "probabilities", "threshold": "0.3"}),
        # a smaller output than the input (pooled), resized back to the frame
        "pooled_relu": model(
            "pool",
            [conv(["image", "w"], "c"),
             helper.make_node("MaxPool", ["c"], ["p"], kernel_shape=[2, 2], strides=[2, 2]),
             helper.make_node("Relu", ["p"], ["glass"])],
            {"w": w}, [1, 3, 16, 16], [1, 1, 8, 8], {"scale": "0.00392156862745098"}),
    }
    for name, data in seeds.items():
        (out / f"seed_{name}.onnx").write_bytes(data)


if __name__ == "__main__":
    main(Path(sys.argv[1]))
