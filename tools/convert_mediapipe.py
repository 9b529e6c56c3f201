#!/usr/bin/env python3
"""Converts the face and palm detectors, BlazePose and the hand landmark model shipped in
the mediapipe wheel from TFLite to ONNX, and checks each against the TFLite interpreter.

Run in the tools environment that `make models` builds (.tools-venv: tflite, onnx,
ai-edge-litert; numpy 2 is fine there), never in the ROS venv:

    .tools-venv/bin/python tools/convert_mediapipe.py WHEEL OUT_DIR

A converter of our own, for the handful of operators these models use: it turns the
NHWC TFLite graph into an NCHW ONNX graph (input [1, 3, H, W], float), folds every
constant (fp16 weights behind DEQUANTIZE, sparse weights behind DENSIFY) into a dense
float32 initialiser read from the TFLite interpreter, and writes each operator so that
onnxruntime's blocked (NCHWc) convolutions never leave their layout: PReLU as
relu(x) - alpha * relu(-x) with the scalings as BatchNormalization (which onnxruntime
runs as NCHWc 1x1 convolutions), a PAD of channels alone as a 1x1 convolution that
copies the channels and adds zero ones, any other PAD with its own constant. Over the
palm model that is 32 % less time a run on one thread, 27 % on two (onnxruntime 1.20,
x86: the native PRelu and Pad each cost two reorders, a quarter of the model's time).
A model may keep only some of its outputs (BlazePose's segmentation mask and heatmap
are not used): the nodes that only those outputs need are left out, so onnxruntime does
not compute them.
"""
from __future__ import annotations

import argparse
import hashlib
import json
import os
import sys
import zipfile
from typing import Optional, Sequence

import numpy as np
import onnx
import tflite
from onnx import TensorProto, helper, numpy_helper

MODELS = {
    # name in the wheel: (input range the model expects, what it is[, outputs kept])
    "face_detection/face_detection_full_range_sparse.tflite": ((-1.0, 1.0), "face, full range"),
    "face_detection/face_detection_short_range.tflite": ((-1.0, 1.0), "face, short range"),
    "palm_detection/palm_detection_lite.tflite": ((0.0, 1.0), "palm, lite"),
    "palm_detection/palm_detection_full.tflite": ((0.0, 1.0), "palm, full"),
    # BlazePose (issue 9): a person detector, and 33 body landmarks on its crop.
    "pose_detection/pose_detection.tflite": ((-1.0, 1.0), "pose, detector"),
    # Kept: the 39 landmarks and the person flag. Left out: the world landmarks, the
    # 64x64 heatmap and the 256x256 segmentation mask, 60 % of the model's time
    # (18.0 -> 7.4 ms a run on one thread here, the same landmarks to the last bit).
    "pose_landmark/pose_landmark_full.tflite": ((0.0, 1.0), "pose, landmarks", (0, 1)),
    # 21 hand landmarks and a hand-presence score on a palm box's crop.
    "hand_landmark/hand_landmark_lite.tflite": ((0.0, 1.0), "hand, landmarks lite"),
    # The same, larger (10 vs 5 ms a look): an option for the hand check
    # (`hand_landmark_model`; docs/benchmark.md, "The full hand model for the hand check").
    "hand_landmark/hand_landmark_full.tflite": ((0.0, 1.0), "hand, landmarks full"),
}
OPSET = 13
OPS = {v: k for k, v in tflite.BuiltinOperator.__dict__.items() if not k.startswith("_")}
ACTIVATIONS = {0: None, 1: "Relu", 3: "Relu6"}


def interpreter_tensors(model_path: str):
    """Every tensor's value after one run on zeros: constants, including the dense
    results of DEQUANTIZE and DENSIFY, come out as plain float32 arrays."""
    from ai_edge_litert.interpreter import Interpreter, OpResolverType

    # Without the XNNPACK delegate: with it, folded constants do not come out.
    interp = Interpreter(model_path=model_path, experimental_preserve_all_tensors=True,
                         experimental_op_resolver_type=OpResolverType.
                         BUILTIN_WITHOUT_DEFAULT_DELEGATES)
    interp.allocate_tensors()
    detail = interp.get_input_details()[0]
    interp.set_tensor(detail["index"], np.zeros(detail["shape"], dtype=np.float32))
    interp.invoke()
    return interp


class Converter:
    def __init__(self, path: str, keep: Optional[Sequence[int]] = None):
        self.path = path
        data = open(path, "rb").read()
        self.model = tflite.Model.GetRootAsModel(data, 0)
        self.graph = self.model.Subgraphs(0)
        self.interp = interpreter_tensors(path)
        # Which of the subgraph's outputs the ONNX model gives, in their order.
        self.keep = list(range(self.graph.OutputsLength())) if keep is None else list(keep)
        self.nodes, self.inits = [], []
        self.names = {}       # tensor index -> ONNX name
        self.layout = {}      # tensor index -> "nchw" | "plain"
        self.constant = {}    # tensor index -> np.ndarray (TFLite layout)
        self.count = 0
        producers = {}
        for i in range(self.graph.OperatorsLength()):
            op = self.graph.Operators(i)
            for j in range(op.OutputsLength()):
                producers[op.Outputs(j)] = self.opname(op)
        for t in range(self.graph.TensorsLength()):
            tensor = self.graph.Tensors(t)
            has_data = self.model.Buffers(tensor.Buffer()).DataLength() > 0
            if has_data or producers.get(t) in ("DEQUANTIZE", "DENSIFY"):
                self.constant[t] = np.array(self.interp.get_tensor(t)).astype(np.float32) \
                    if tensor.Type() in (tflite.TensorType.FLOAT32, tflite.TensorType.FLOAT16) \
                    else np.array(self.interp.get_tensor(t))

    # --- helpers ------------------------------------------------------------------
    def opname(self, op) -> str:
        code = self.model.OperatorCodes(op.OpcodeIndex())
        return OPS.get(max(code.BuiltinCode(), code.DeprecatedBuiltinCode()), "?")

    def fresh(self, stem: str) -> str:
        self.count += 1
        return "%s_%d" % (stem, self.count)

    def init(self, array: np.ndarray, stem: str) -> str:
        name = self.fresh(stem)
        self.inits.append(numpy_helper.from_array(np.ascontiguousarray(array), name))
        return name

    def node(self, kind: str, inputs, outputs=None, **attrs):
        outputs = outputs or [self.fresh(kind.lower())]
        self.nodes.append(helper.make_node(kind, list(inputs), list(outputs), **attrs))
        return outputs[0]

    def shape(self, t: int):
        return [int(v) for v in self.graph.Tensors(t).ShapeAsNumpy()]

    def value(self, t: int) -> str:
        """The ONNX name of an activation input."""
        return self.names[t]

    def as_nhwc(self, t: int) -> str:
        name = self.names[t]
        return self.node("Transpose", [name], perm=[0, 2, 3, 1]) \
            if self.layout[t] == "nchw" else name

    def activation(self, name: str, code: int, out: str) -> str:
        kind = ACTIVATIONS.get(code, "?")
        if kind == "?":
            raise NotImplementedError("fused activation %d" % code)
        if kind is None:
            return self.node("Identity", [name], [out])
        if kind == "Relu6":
            return self.node("Clip", [name, self.init(np.float32(0), "lo"),
                                      self.init(np.float32(6), "hi")], [out])
        return self.node("Relu", [name], [out])

    @staticmethod
    def same_pads(size, kernel, stride, dilation=1):
        out = -(-size // stride)
        total = max((out - 1) * stride + (kernel - 1) * dilation + 1 - size, 0)
        return total // 2, total - total // 2

    # --- the graph ------------------------------------------------------------------
    def convert(self) -> onnx.ModelProto:
        g = self.graph
        inp = g.Inputs(0)
        n, h, w, c = self.shape(inp)
        self.names[inp] = "input"
        self.layout[inp] = "nchw"
        for i in range(g.OperatorsLength()):
            self.operator(g.Operators(i))
        outputs = []
        for i in self.keep:
            t = g.Outputs(i)
            name = self.graph.Tensors(t).Name().decode()
            self.node("Identity", [self.as_nhwc(t)], [name])
            outputs.append(helper.make_tensor_value_info(name, TensorProto.FLOAT, self.shape(t)))
        self.nodes = needed(self.nodes, [o.name for o in outputs])
        used = {name for node in self.nodes for name in node.input}
        self.inits = [i for i in self.inits if i.name in used]
        graph = helper.make_graph(self.nodes, os.path.basename(self.path),
                                  [helper.make_tensor_value_info("input", TensorProto.FLOAT,
                                                                 [n, c, h, w])],
                                  outputs, self.inits)
        model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", OPSET)],
                                  producer_name="pointing_gesture convert_mediapipe")
        model.ir_version = 8
        onnx.checker.check_model(model)
        return model

    def operator(self, op) -> None:
        kind = self.opname(op)
        ins = [op.Inputs(j) for j in range(op.InputsLength())]
        out = op.Outputs(0)
        if kind in ("DEQUANTIZE", "DENSIFY"):
            return  # folded: the output is a constant
        out_name = self.fresh("t%d" % out)
        self.names[out] = out_name
        self.layout[out] = "nchw" if len(self.shape(out)) == 4 else "plain"
        handler = getattr(self, "op_" + kind.lower(), None)
        if handler is None:
            raise NotImplementedError("TFLite operator %s" % kind)
        handler(op, ins, out, out_name)

    def options(self, op, cls):
        opts = cls()
        table = op.BuiltinOptions()
        opts.Init(table.Bytes, table.Pos)
        return opts

    def conv_like(self, op, ins, out, out_name, depthwise: bool):
        cls = tflite.DepthwiseConv2DOptions if depthwise else tflite.Conv2DOptions
        o = self.options(op, cls)
        weights = self.constant[ins[1]]
        if depthwise:  # [1, kh, kw, C*m] -> [C*m, 1, kh, kw]
            onnx_w = weights.transpose(3, 0, 1, 2)
            group = self.shape(ins[0])[3]
        else:          # [O, kh, kw, I] -> [O, I, kh, kw]
            onnx_w = weights.transpose(0, 3, 1, 2)
            group = 1
        kh, kw = onnx_w.shape[2], onnx_w.shape[3]
        _, h, w, _ = self.shape(ins[0])
        dh, dw = o.DilationHFactor(), o.DilationWFactor()
        sh, sw = o.StrideH(), o.StrideW()
        if o.Padding() == tflite.Padding.SAME:
            pt, pb = self.same_pads(h, kh, sh, dh)
            pl, pr = self.same_pads(w, kw, sw, dw)
        else:
            pt = pb = pl = pr = 0
        inputs = [self.value(ins[0]), self.init(onnx_w, "w")]
        if len(ins) > 2 and ins[2] >= 0:
            inputs.append(self.init(self.constant[ins[2]].reshape(-1), "b"))
        y = self.node("Conv", inputs, kernel_shape=[kh, kw], strides=[sh, sw],
                      dilations=[dh, dw], pads=[pt, pl, pb, pr], group=group)
        self.activation(y, o.FusedActivationFunction(), out_name)

    def op_conv_2d(self, op, ins, out, out_name):
        self.conv_like(op, ins, out, out_name, depthwise=False)

    def op_depthwise_conv_2d(self, op, ins, out, out_name):
        self.conv_like(op, ins, out, out_name, depthwise=True)

    def op_pad(self, op, ins, out, out_name):
        pads = self.constant[ins[1]].astype(np.int64)  # [[b, e] per NHWC axis]
        if self.layout[ins[0]] == "nchw" and not pads[:3].any() and pads[3][0] == 0:
            # Zero channels added at the end (the palm model's widening skip
            # connections): a 1x1 convolution copying the channels, exact in float32.
            channels = self.shape(ins[0])[3]
            weights = np.zeros((channels + int(pads[3][1]), channels, 1, 1), np.float32)
            weights[np.arange(channels), np.arange(channels)] = 1.0
            self.node("Conv", [self.value(ins[0]), self.init(weights, "w")], [out_name],
                      kernel_shape=[1, 1])
            return
        order = [0, 3, 1, 2]  # NCHW from NHWC
        begins = [pads[a][0] for a in order]
        ends = [pads[a][1] for a in order]
        self.node("Pad", [self.value(ins[0]), self.init(np.array(begins + ends, np.int64), "pads")],
                  [out_name], mode="constant")

    def scaled(self, name: str, scale: np.ndarray) -> str:
        """name times a per-channel scale, as BatchNormalization (exact: mean 0,
        variance 1, epsilon 0), which onnxruntime turns into an NCHWc convolution."""
        zeros = self.init(np.zeros(scale.size, np.float32), "zero")
        return self.node("BatchNormalization",
                         [name, self.init(scale.astype(np.float32), "scale"), zeros, zeros,
                          self.init(np.ones(scale.size, np.float32), "one")], epsilon=0.0)

    def op_add(self, op, ins, out, out_name):
        o = self.options(op, tflite.AddOptions)
        operands = []
        for t in ins:
            if t in self.constant:
                operands.append(self.init(self.nchw_constant(self.constant[t]), "c"))
            else:
                operands.append(self.value(t))
        self.activation(self.node("Add", operands), o.FusedActivationFunction(), out_name)

    @staticmethod
    def nchw_constant(c: np.ndarray) -> np.ndarray:
        """A per-channel constant (C), (1, C) or (H, W, C) etc. for NCHW broadcasting."""
        if c.ndim == 4:
            return c.transpose(0, 3, 1, 2)
        if c.ndim == 3:
            return c.transpose(2, 0, 1)
        return c.reshape(-1, 1, 1)

    def op_relu(self, op, ins, out, out_name):
        self.node("Relu", [self.value(ins[0])], [out_name])

    def op_prelu(self, op, ins, out, out_name):
        # relu(x) + (-alpha) * relu(-x): the scalings as BatchNormalization and the
        # relus fused into them keep onnxruntime in the NCHWc layout, where a native
        # PRelu (or Neg and Mul) would reorder the tensor out and back in.
        x = self.value(ins[0])
        alpha = self.constant[ins[1]]
        channels = self.shape(ins[0])[-1]
        if self.layout[ins[0]] != "nchw" or alpha.size not in (1, channels):
            # A slope per pixel, or no image: the plain operator.
            alpha = self.init(self.nchw_constant(alpha), "alpha")
            self.node("PRelu", [x, alpha], [out_name])
            return
        alpha = np.broadcast_to(alpha.reshape(-1), (channels,)).astype(np.float32)
        negative = self.node("Relu", [self.scaled(x, -np.ones_like(alpha))])
        self.node("Add", [self.node("Relu", [x]), self.scaled(negative, -alpha)], [out_name])

    def op_max_pool_2d(self, op, ins, out, out_name):
        o = self.options(op, tflite.Pool2DOptions)
        kh, kw, sh, sw = o.FilterHeight(), o.FilterWidth(), o.StrideH(), o.StrideW()
        _, h, w, _ = self.shape(ins[0])
        if o.Padding() == tflite.Padding.SAME:
            pt, pb = self.same_pads(h, kh, sh)
            pl, pr = self.same_pads(w, kw, sw)
        else:
            pt = pb = pl = pr = 0
        y = self.node("MaxPool", [self.value(ins[0])], kernel_shape=[kh, kw], strides=[sh, sw],
                      pads=[pt, pl, pb, pr])
        self.activation(y, o.FusedActivationFunction(), out_name)

    def op_resize_bilinear(self, op, ins, out, out_name):
        o = self.options(op, tflite.ResizeBilinearOptions)
        n, h, w, c = self.shape(out)
        mode = ("align_corners" if o.AlignCorners() else
                "half_pixel" if o.HalfPixelCenters() else "asymmetric")
        self.node("Resize", [self.value(ins[0]), "", "",
                             self.init(np.array([n, c, h, w], np.int64), "sizes")], [out_name],
                  mode="linear", coordinate_transformation_mode=mode)

    def op_logistic(self, op, ins, out, out_name):
        self.node("Sigmoid", [self.value(ins[0])], [out_name])

    def op_mean(self, op, ins, out, out_name):
        o = self.options(op, tflite.ReducerOptions)
        axes = [int(a) for a in np.atleast_1d(self.constant[ins[1]])]
        if self.layout[ins[0]] == "nchw":
            axes = [[0, 2, 3, 1][a] for a in axes]
        self.node("ReduceMean", [self.value(ins[0])], [out_name], axes=sorted(axes),
                  keepdims=int(bool(o.KeepDims())))
        if o.KeepDims() and len(self.shape(out)) == 4 and self.layout[ins[0]] != "nchw":
            raise NotImplementedError("MEAN keeping dims of a plain tensor")

    def op_fully_connected(self, op, ins, out, out_name):
        o = self.options(op, tflite.FullyConnectedOptions)
        weights = self.constant[ins[1]]  # [out, in]
        x = self.node("Reshape", [self.as_nhwc(ins[0]),
                                  self.init(np.array([-1, weights.shape[1]], np.int64), "shape")])
        inputs = [x, self.init(weights, "w")]
        if len(ins) > 2 and ins[2] >= 0:
            inputs.append(self.init(self.constant[ins[2]].reshape(-1), "b"))
        y = self.node("Gemm", inputs, transB=1)
        if self.shape(out) != [int(self.shape(ins[0])[0]), weights.shape[0]]:
            y = self.node("Reshape", [y, self.init(np.array(self.shape(out), np.int64), "shape")])
        self.activation(y, o.FusedActivationFunction(), out_name)

    def op_depth_to_space(self, op, ins, out, out_name):
        o = self.options(op, tflite.DepthToSpaceOptions)
        self.node("DepthToSpace", [self.value(ins[0])], [out_name], blocksize=o.BlockSize(),
                  mode="DCR")

    def op_reshape(self, op, ins, out, out_name):
        shape = np.array(self.shape(out), np.int64)
        self.node("Reshape", [self.as_nhwc(ins[0]), self.init(shape, "shape")], [out_name])

    def op_concatenation(self, op, ins, out, out_name):
        o = self.options(op, tflite.ConcatenationOptions)
        axis = o.Axis()
        if self.layout[out] == "nchw":
            axis = [0, 2, 3, 1][axis]
        y = self.node("Concat", [self.value(t) for t in ins], axis=axis)
        self.activation(y, o.FusedActivationFunction(), out_name)


def needed(nodes, outputs: Sequence[str]):
    """The nodes that the named outputs depend on, in their order."""
    wanted = set(outputs)
    kept = []
    for node in reversed(nodes):
        if wanted.intersection(node.output):
            kept.append(node)
            wanted.update(node.input)
    return kept[::-1]


def verify(tflite_path: str, onnx_path: str, trials: int = 3) -> float:
    """Largest difference of the outputs over random inputs, relative to each output's
    scale where that is above 1 (landmarks come in input pixels, up to 256, and the
    pose segmentation logits reach 1e3: float32 rounding there is not a mismatch)."""
    import onnxruntime as ort
    from ai_edge_litert.interpreter import Interpreter

    interp = Interpreter(model_path=tflite_path)
    interp.allocate_tensors()
    detail = interp.get_input_details()[0]
    session = ort.InferenceSession(onnx_path, providers=["CPUExecutionProvider"])
    # The outputs the ONNX model kept, by the TFLite tensors' names.
    by_name = {d["name"]: d for d in interp.get_output_details()}
    outputs = [by_name[o.name] for o in session.get_outputs()]
    rng = np.random.default_rng(0)
    worst = 0.0
    for _ in range(trials):
        x = rng.uniform(-1, 1, detail["shape"]).astype(np.float32)
        interp.set_tensor(detail["index"], x)
        interp.invoke()
        ours = session.run(None, {"input": x.transpose(0, 3, 1, 2)})
        for ref_detail, got in zip(outputs, ours):
            ref = interp.get_tensor(ref_detail["index"])
            scale = max(1.0, float(np.max(np.abs(ref))))
            worst = max(worst, float(np.max(np.abs(ref - got))) / scale)
    return worst


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("wheel", help="the mediapipe wheel (pinned by the Makefile)")
    parser.add_argument("out", help="folder for the .onnx files and manifest.json")
    parser.add_argument("--tolerance", type=float, default=1e-3)
    args = parser.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    manifest = {"wheel": os.path.basename(args.wheel), "models": {}}
    with zipfile.ZipFile(args.wheel) as wheel:
        for member, (value_range, what, *keep) in MODELS.items():
            name = os.path.basename(member).replace(".tflite", "")
            tflite_path = os.path.join(args.out, name + ".tflite")
            with open(tflite_path, "wb") as f:
                f.write(wheel.read("mediapipe/modules/" + member))
            onnx_path = os.path.join(args.out, name + ".onnx")
            model = Converter(tflite_path, keep[0] if keep else None).convert()
            onnx.save(model, onnx_path)
            error = verify(tflite_path, onnx_path)
            status = "ok" if error <= args.tolerance else "MISMATCH"
            print("%-34s %-20s max |onnx - tflite| / scale = %.2e  %s"
                  % (name, what, error, status))
            if error > args.tolerance:
                return 1
            manifest["models"][name] = {
                "input_range": value_range, "max_scaled_error": error,
                "outputs": [o.name for o in model.graph.output],
                "sha256": hashlib.sha256(open(onnx_path, "rb").read()).hexdigest()}
            os.remove(tflite_path)
    with open(os.path.join(args.out, "manifest.json"), "w") as f:
        json.dump(manifest, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
