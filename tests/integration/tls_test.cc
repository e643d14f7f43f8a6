// TLS end to end (issue 15, item 6), with certificates made by openssl in
// the test: a server with a certificate and key serves a TLS client that
// trusts its CA (the CLI through SEAPROP_CA_FILE, a worker through
// --ca-file, which runs a case to the end); a plaintext client and a client
// trusting another CA are refused.
#include <gtest/gtest.h>
#include <httplib.h>

#include <cstdlib>
#include <fstream>

#include "tests/integration/service_harness.h"

namespace seaprop::testing {
namespace {

// A CA, a server certificate it signs for 127.0.0.1 / localhost, and a
// second, unrelated CA, in `dir`.
struct Certificates {
  std::string ca, server_cert, server_key, other_ca;
};

Certificates make_certificates(const std::string& dir) {
  const std::string quiet = " > " + dir + "/openssl.log 2>&1";
  std::ofstream(dir + "/san.cnf") << "subjectAltName=IP:127.0.0.1,DNS:localhost\n";
  const std::vector<std::string> commands = {
      "openssl req -x509 -newkey rsa:2048 -nodes -keyout " + dir + "/ca.key -out " + dir +
          "/ca.pem -days 2 -subj '/CN=seaprop test CA'",
      "openssl req -newkey rsa:2048 -nodes -keyout " + dir + "/server.key -out " + dir +
          "/server.csr -subj '/CN=localhost'",
      "openssl x509 -req -in " + dir + "/server.csr -CA " + dir + "/ca.pem -CAkey " + dir +
          "/ca.key -CAcreateserial -out " + dir + "/server.pem -days 2 -extfile " + dir + "/san.cnf",
      "openssl req -x509 -newkey rsa:2048 -nodes -keyout " + dir + "/other.key -out " + dir +
          "/other.pem -days 2 -subj '/CN=another CA'",
  };
  for (const auto& c : commands) {
    if (std::system((c + quiet).c_str()) != 0) throw std::runtime_error(c + ": " + read_file(dir + "/openssl.log"));
  }
  return {dir + "/ca.pem", dir + "/server.pem", dir + "/server.key", dir + "/other.pem"};
}

class Tls : public ::testing::Test {
 protected:
  static std::string cert_dir() {
    char pattern[] = "/tmp/seaprop-tls-XXXXXX";
    return mkdtemp(pattern);
  }
  Tls() : dir_(cert_dir()), certs_(make_certificates(dir_)), service_(flags(certs_)) {}
  ~Tls() override { std::system(("rm -rf '" + dir_ + "'").c_str()); }

  static ServerFlags flags(const Certificates& c) {
    ServerFlags f;
    f.extra = {"--tls-cert", c.server_cert, "--tls-key", c.server_key, "--http-listen", "127.0.0.1:0"};
    return f;
  }
  // `attempts` 1 for a call expected to fail: no retries with backoff.
  client::SeapropClient client_trusting(const std::string& ca_path, int attempts = 6) {
    client::ClientConfig config = service_.client_config(service_.user_token());
    config.tls = true;
    config.ca_pem = read_file(ca_path);
    client::RetryPolicy retry;
    retry.max_attempts = attempts;
    return client::SeapropClient(config, retry);
  }

  std::string dir_;
  Certificates certs_;
  ServiceHarness service_;
};

TEST_F(Tls, ClientTrustingTheCaIsServedPlaintextAndAnotherCaAreRefused) {
  v1::ListCasesResponse cases;
  auto trusted = client_trusting(certs_.ca);
  const grpc::Status ok = trusted.list_cases({}, &cases);
  EXPECT_TRUE(ok.ok()) << ok.error_message();

  const grpc::Status plaintext = service_.client().list_cases({}, &cases);  // the harness's client: no TLS
  EXPECT_FALSE(plaintext.ok());
  EXPECT_EQ(plaintext.error_code(), grpc::StatusCode::UNAVAILABLE) << plaintext.error_message();

  auto untrusted = client_trusting(certs_.other_ca, 1);
  const grpc::Status refused = untrusted.list_cases({}, &cases);
  EXPECT_FALSE(refused.ok());
  EXPECT_EQ(refused.error_code(), grpc::StatusCode::UNAVAILABLE) << refused.error_message();

  // The CLI: TLS from SEAPROP_CA_FILE; without it, plain text is refused.
  std::string out, err;
  EXPECT_EQ(service_.run_cli({"runs"}, &out, &err, {"SEAPROP_CA_FILE=" + certs_.ca}), 0) << err;
  EXPECT_NE(service_.run_cli({"runs"}, &out, &err), 0);
  EXPECT_NE(service_.run_cli({"runs"}, &out, &err, {"SEAPROP_CA_FILE=" + certs_.other_ca}), 0);
}

TEST_F(Tls, AWorkerOverTlsRunsACaseToTheEnd) {
  service_.start_worker("tls", {"--ca-file", certs_.ca});
  std::string out, err;
  ASSERT_EQ(service_.run_cli({"case", "create", source_path("examples/dtc_calm.yaml")}, &out, &err,
                             {"SEAPROP_CA_FILE=" + certs_.ca}),
            0)
      << err;
  auto client = client_trusting(certs_.ca);
  v1::SubmitRunRequest request;
  request.set_case_id(std::stoll(out));
  request.set_model(v1::MODEL_KIND_ACTUATOR_DISK);
  request.add_overrides("numerics.duration_s=3");
  v1::Run run;
  const grpc::Status submitted = client.submit_run(request, &run);
  ASSERT_TRUE(submitted.ok()) << submitted.error_message();
  const bool ended = wait_until(
      [&] {
        return client.get_run(run.id(), &run).ok() &&
               (run.state() == v1::SUCCEEDED || run.state() == v1::FAILED || run.state() == v1::CANCELLED);
      },
      std::chrono::seconds(60));
  ASSERT_TRUE(ended) << "state " << v1::RunState_Name(run.state()) << "\n" << service_.worker_log("tls");
  EXPECT_EQ(run.state(), v1::SUCCEEDED) << run.error() << "\n" << service_.worker_log("tls");
}

// The web monitor under TLS: HTTPS with the gRPC port's certificate, a
// Secure session cookie, and no plain HTTP on its port.
TEST_F(Tls, WebMonitorIsHttpsWithTheSameCertificateAndASecureCookie) {
  const int port = service_.http_port();
  ASSERT_GT(port, 0) << service_.server_log();
  EXPECT_NE(service_.server_log().find("url=https://127.0.0.1:" + std::to_string(port)), std::string::npos);
  httplib::SSLClient https("127.0.0.1", port);
  https.set_ca_cert_path(certs_.ca.c_str());
  https.enable_server_certificate_verification(true);
  const auto runs = https.Get("/runs", {{"Authorization", "Bearer " + service_.user_token()}});
  ASSERT_TRUE(runs) << httplib::to_string(runs.error());
  EXPECT_EQ(runs->status, 200);
  EXPECT_NE(runs->body.find("<table class=\"grid\" id=\"runs\">"), std::string::npos) << runs->body;
  const auto login = https.Post("/login", "token=" + service_.user_token(), "application/x-www-form-urlencoded");
  ASSERT_TRUE(login);
  EXPECT_EQ(login->status, 303);
  EXPECT_NE(login->get_header_value("Set-Cookie").find("; Secure"), std::string::npos)
      << login->get_header_value("Set-Cookie");

  httplib::SSLClient untrusting("127.0.0.1", port);
  untrusting.set_ca_cert_path(certs_.other_ca.c_str());
  untrusting.enable_server_certificate_verification(true);
  EXPECT_FALSE(untrusting.Get("/runs"));
  EXPECT_EQ(http_get(port, "/runs", {"Authorization: Bearer " + service_.user_token()}).status, 0)
      << "plain HTTP on the HTTPS port";
}

}  // namespace
}  // namespace seaprop::testing
