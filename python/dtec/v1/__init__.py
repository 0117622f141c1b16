"""Version 1 of the protocol of `dtec serve` (proto/dtec/v1/edge.proto): the
stubs edge_pb2 (messages) and edge_pb2_grpc (EdgeControllerStub), generated
at build time by protoc into this package. dtec.client wraps them."""
