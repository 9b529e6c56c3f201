"""Hand and face detectors behind one interface (`Detector.detect`), with ONNX backends:
the face and palm models shipped in the mediapipe wheel (converted by `make models`)
and a generic YOLO model that a user brings."""
