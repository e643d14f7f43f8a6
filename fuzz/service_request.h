// How a service fuzzer's input becomes a request: byte 0 picks the RPC
// (its low 7 bits, modulo the fuzzer's RPC count) and the encoding of the
// rest: binary protobuf as on the wire (high bit clear), or protobuf text
// format (high bit set), which lets mutations of readable seeds stay
// well-formed. Bytes that do not parse are not a request (the gRPC server
// answers them with INTERNAL before any handler runs). A text-format
// message is passed through the wire format first: the text parser accepts
// what the wire parser refuses (a proto3 string that is not UTF-8), and only
// what arrives on the wire reaches a handler.
#pragma once

#include <google/protobuf/text_format.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace seaprop::server::fuzz {

struct FuzzRequest {
  FuzzRequest(const uint8_t* data, size_t size, int rpcs)
      : rpc(size > 0 ? (data[0] & 0x7f) % rpcs : -1),
        text(size > 0 && (data[0] & 0x80) != 0),
        body(size > 0 ? reinterpret_cast<const char*>(data) + 1 : nullptr),
        body_size(size > 0 ? size - 1 : 0) {}

  // Parses the body into `*message`; false when it is not one.
  bool parse(google::protobuf::Message* message) const {
    if (rpc < 0) return false;
    if (!text) return message->ParseFromArray(body, static_cast<int>(body_size));
    google::protobuf::TextFormat::Parser parser;
    parser.AllowPartialMessage(true);
    if (!parser.ParseFromString(std::string(body, body_size), message)) return false;
    return message->ParseFromString(message->SerializeAsString());
  }

  int rpc;    // -1 for an empty input
  bool text;  // body in text format
  const char* body;
  size_t body_size;
};

}  // namespace seaprop::server::fuzz
