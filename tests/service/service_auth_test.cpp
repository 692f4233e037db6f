// Authentication: with a token file every call, including health checks, needs
// `authorization: Bearer <token>`; a missing or wrong token is UNAUTHENTICATED. Without one the
// server refuses to listen on anything but loopback.
#include "grpc/health/v1/health.grpc.pb.h"

#include <cstdlib>

#include "service_fixture.h"

namespace spectra::service::test {
namespace {

class ServiceAuth : public ::testing::Test {
 protected:
  ServiceAuth() {
    token_path_ = dir_.path + "/token";
    std::ofstream(token_path_) << "s3cret-token\n";  // the trailing newline is not part of it
    ServerOptions o;
    o.token_file = token_path_;
    server_ = std::make_unique<TestServer>(dir_.path + "/results", o);
  }
  grpc::Status list_with(const char* authorization) {
    auto stub = server_->client();
    auto ctx = context_with_deadline();
    if (authorization) ctx->AddMetadata("authorization", authorization);
    v1::ListJobsResponse list;
    return stub->ListJobs(ctx.get(), {}, &list);
  }

  TempDir dir_;
  std::string token_path_;
  std::unique_ptr<TestServer> server_;
};

TEST_F(ServiceAuth, MissingOrWrongTokenIsRefused) {
  const grpc::Status missing = list_with(nullptr);
  EXPECT_EQ(missing.error_code(), grpc::StatusCode::UNAUTHENTICATED) << missing.error_message();
  const grpc::Status wrong = list_with("Bearer s3cret-tokeN");
  EXPECT_EQ(wrong.error_code(), grpc::StatusCode::UNAUTHENTICATED) << wrong.error_message();
  EXPECT_EQ(list_with("s3cret-token").error_code(), grpc::StatusCode::UNAUTHENTICATED);  // no scheme
  EXPECT_EQ(list_with("Bearer s3cret-token-and-more").error_code(), grpc::StatusCode::UNAUTHENTICATED);
  const grpc::Status right = list_with("Bearer s3cret-token");
  EXPECT_TRUE(right.ok()) << right.error_message();
}

TEST_F(ServiceAuth, SubmitWithoutTokenQueuesNothing) {
  auto stub = server_->client();
  auto ctx = context_with_deadline();
  v1::SubmitSweepResponse response;
  EXPECT_EQ(stub->SubmitSweep(ctx.get(), temperature_request({"3000"}), &response).error_code(),
            grpc::StatusCode::UNAUTHENTICATED);
  auto ctx2 = context_with_deadline();
  ctx2->AddMetadata("authorization", "Bearer s3cret-token");
  v1::ListJobsResponse list;
  ASSERT_TRUE(stub->ListJobs(ctx2.get(), {}, &list).ok());
  EXPECT_EQ(list.jobs_size(), 0);
}

// grpc.health.v1.Health/Check for the RenderService, through the generated stub.
grpc::Status health_check(const std::string& address, const char* authorization, int* serving_status) {
  auto channel = grpc::CreateChannel(address, grpc::InsecureChannelCredentials());
  grpc::health::v1::HealthCheckRequest request;
  request.set_service("spectra.v1.RenderService");
  grpc::health::v1::HealthCheckResponse response;
  auto ctx = context_with_deadline();
  if (authorization) ctx->AddMetadata("authorization", authorization);
  const grpc::Status s = grpc::health::v1::Health::NewStub(channel)->Check(ctx.get(), request, &response);
  *serving_status = s.ok() ? int(response.status()) : -1;
  return s;
}

TEST_F(ServiceAuth, HealthCheckNeedsTheTokenToo) {
  // Refused before the health service runs, as UNAUTHENTICATED (not CANCELLED, which would
  // tell a client to retry), and no serving status comes back.
  int status = -1;
  const grpc::Status missing = health_check(server_->address(), nullptr, &status);
  EXPECT_EQ(missing.error_code(), grpc::StatusCode::UNAUTHENTICATED) << missing.error_message();
  EXPECT_EQ(status, -1);
  const grpc::Status wrong = health_check(server_->address(), "Bearer wrong", &status);
  EXPECT_EQ(wrong.error_code(), grpc::StatusCode::UNAUTHENTICATED) << wrong.error_message();
  EXPECT_EQ(status, -1);
  const grpc::Status s = health_check(server_->address(), "Bearer s3cret-token", &status);
  ASSERT_TRUE(s.ok()) << s.error_message();
  EXPECT_EQ(status, 1);  // SERVING
}

// grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo by hand, as grpcurl calls it:
// ServerReflectionRequest{list_services = 7: string}; the answer lists the service names.
std::string reflection_list(const std::string& address, const char* authorization = nullptr,
                            grpc::Status* status = nullptr) {
  auto channel = grpc::CreateChannel(address, grpc::InsecureChannelCredentials());
  auto ctx = context_with_deadline(20);
  if (authorization) ctx->AddMetadata("authorization", authorization);
  const grpc::internal::RpcMethod method("/grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo",
                                         grpc::internal::RpcMethod::BIDI_STREAMING);
  std::unique_ptr<grpc::ClientReaderWriter<grpc::ByteBuffer, grpc::ByteBuffer>> stream(
      grpc::internal::ClientReaderWriterFactory<grpc::ByteBuffer, grpc::ByteBuffer>::Create(channel.get(), method,
                                                                                           ctx.get()));
  const std::string wire = std::string("\x3a\x01*");  // list_services = "*"
  grpc::Slice slice(wire);
  grpc::ByteBuffer request(&slice, 1), response;
  std::string bytes;
  if (stream->Write(request) && stream->WritesDone() && stream->Read(&response)) {
    std::vector<grpc::Slice> slices;
    if (response.Dump(&slices).ok())
      for (const auto& sl : slices) bytes.append(reinterpret_cast<const char*>(sl.begin()), sl.size());
  }
  const grpc::Status s = stream->Finish();
  if (status) *status = s;
  return bytes;
}

TEST_F(ServiceAuth, ReflectionNeedsTheTokenToo) {
  for (const char* authorization : {static_cast<const char*>(nullptr), "Bearer wrong"}) {
    grpc::Status s;
    const std::string listing = reflection_list(server_->address(), authorization, &s);
    EXPECT_EQ(s.error_code(), grpc::StatusCode::UNAUTHENTICATED) << s.error_message();
    EXPECT_EQ(listing.find("spectra.v1.RenderService"), std::string::npos);
  }
  grpc::Status s;
  EXPECT_NE(reflection_list(server_->address(), "Bearer s3cret-token", &s).find("spectra.v1.RenderService"),
            std::string::npos);
  EXPECT_TRUE(s.ok()) << s.error_message();
}

TEST(ServiceReflection, ListsTheRenderServiceAndHealth) {
  TempDir dir;
  TestServer server(dir.path);
  const std::string listing = reflection_list(server.address());
  EXPECT_NE(listing.find("spectra.v1.RenderService"), std::string::npos);
  EXPECT_NE(listing.find("grpc.health.v1.Health"), std::string::npos);
}

TEST(ServiceHealth, ServingOnLoopbackWithoutToken) {
  TempDir dir;
  TestServer server(dir.path);
  int status = -1;
  ASSERT_TRUE(health_check(server.address(), nullptr, &status).ok());
  EXPECT_EQ(status, 1);
}

// TLS with a self-signed certificate made by the openssl command line for this test.
TEST(ServiceTls, TokenOverTls) {
  TempDir dir;
  const std::string key = dir.path + "/key.pem", cert = dir.path + "/cert.pem", token = dir.path + "/token";
  const std::string cmd = "openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -days 1 "
                          "-subj /CN=localhost -addext subjectAltName=DNS:localhost -keyout " + key + " -out " + cert +
                          " >/dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) GTEST_SKIP() << "no openssl command to make a test certificate";
  std::ofstream(token) << "tls-token";
  ServerOptions o;
  o.listen = "localhost:0";
  o.token_file = token;
  o.tls_cert = cert;
  o.tls_key = key;
  o.jobs.results_dir = dir.path + "/results";
  RenderServer server(o);
  server.start();
  grpc::SslCredentialsOptions ssl;
  ssl.pem_root_certs = read_text(cert);
  auto stub = v1::RenderService::NewStub(
      grpc::CreateChannel("localhost:" + std::to_string(server.port()), grpc::SslCredentials(ssl)));
  v1::ListJobsResponse list;
  auto ctx = context_with_deadline(20);
  EXPECT_EQ(stub->ListJobs(ctx.get(), {}, &list).error_code(), grpc::StatusCode::UNAUTHENTICATED);
  auto ctx2 = context_with_deadline(20);
  ctx2->AddMetadata("authorization", "Bearer tls-token");
  const grpc::Status s = stub->ListJobs(ctx2.get(), {}, &list);
  EXPECT_TRUE(s.ok()) << s.error_code() << ": " << s.error_message();
  // A plaintext client cannot talk to the TLS port.
  auto plain = v1::RenderService::NewStub(
      grpc::CreateChannel("localhost:" + std::to_string(server.port()), grpc::InsecureChannelCredentials()));
  auto ctx3 = context_with_deadline(5);
  ctx3->AddMetadata("authorization", "Bearer tls-token");
  EXPECT_FALSE(plain->ListJobs(ctx3.get(), {}, &list).ok());
  server.shutdown();
}

TEST(ServiceAuthOptions, PublicAddressNeedsAToken) {
  TempDir dir;
  ServerOptions o;
  o.listen = "0.0.0.0:0";
  o.jobs.results_dir = dir.path;
  try {
    RenderServer server(o);
    FAIL() << "a public address without a token was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--token-file"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(is_loopback_address("127.0.0.1:50051"));
  EXPECT_TRUE(is_loopback_address("localhost:1"));
  EXPECT_TRUE(is_loopback_address("[::1]:50051"));
  EXPECT_FALSE(is_loopback_address("0.0.0.0:50051"));
  EXPECT_FALSE(is_loopback_address("[::]:50051"));
  EXPECT_FALSE(is_loopback_address("192.168.1.4:50051"));
}

}  // namespace
}  // namespace spectra::service::test
