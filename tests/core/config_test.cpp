#include "collbing/core/config.h"

#include <doctest/doctest.h>

#include "collbing/core/types.h"
#include "test_support.h"

#include <stdexcept>

using namespace collbing::core;

TEST_CASE("the seed's suggested timing parameters are valid") {
  TimingConfig c;
  CHECK(c.auction_timeout == 25);
  CHECK(c.bid_timeout == 10);
  CHECK(c.confirm_timeout == 5);
  CHECK(c.achieved_task_cycle == 15);
  CHECK(c.exec_msg_cycle == 5);
  CHECK(c.comms_timeout == 10);
  CHECK(validate(c).empty());
}

TEST_CASE("an auction timeout shorter than bid plus confirm plus exec cycle is rejected") {
  TimingConfig c;
  c.auction_timeout = 19;
  const auto errors = validate(c);
  REQUIRE(errors.size() == 1);
  CHECK(errors[0] ==
        "auctionTimeout (19) must be at least bidTimeout + confirmTimeout + execMsgCycle (20)");
}

TEST_CASE("a comms timeout not above the exec message cycle is rejected") {
  TimingConfig c;
  c.comms_timeout = 5;
  const auto errors = validate(c);
  REQUIRE(errors.size() == 1);
  CHECK(errors[0] == "commsTimeout (5) must be greater than execMsgCycle (5)");
}

TEST_CASE("non-positive timing parameters are each reported") {
  TimingConfig c;
  c.bid_timeout = 0;
  c.achieved_task_cycle = -1;
  const auto errors = validate(c);
  CHECK(errors.size() == 2);
}

TEST_CASE("capabilities with the same name are equal and sets compare by inclusion") {
  CHECK(makeCapability("Sonar") == makeCapability("Sonar"));
  CHECK_FALSE(makeCapability("Sonar") == makeCapability("BProd"));
  CapabilitySet have{makeCapability("Sonar"), makeCapability("ACProd"), makeCapability("Sonar")};
  CHECK(have.size() == 2);
  CHECK(have.containsAll(CapabilitySet{makeCapability("ACProd")}));
  CHECK_FALSE(have.containsAll(CapabilitySet{makeCapability("BProd")}));
  CHECK(have.containsAll(CapabilitySet{}));
  CHECK(makeCapability("Sonar").name() == "Sonar");
}

TEST_CASE("a DEMiR-CF instance refuses an invalid timing configuration in every build") {
  collbing::core::testing::ManualClock clock;
  collbing::core::testing::RecordingOutput out;
  collbing::core::testing::FakeAgent agent;
  collbing::core::testing::DistanceCost cost;
  TimingConfig c;
  c.comms_timeout = 5;
  c.auction_timeout = 19;
  CHECK_THROWS_WITH_AS(DEMiRCF(AgentId{"r1"}, CapabilitySet{}, c, {agent, out, clock, cost}),
                       "invalid DEMiR-CF timing configuration: auctionTimeout (19) must be at "
                       "least bidTimeout + confirmTimeout + execMsgCycle (20); commsTimeout (5) "
                       "must be greater than execMsgCycle (5)",
                       std::invalid_argument);
  CHECK_NOTHROW(DEMiRCF(AgentId{"r1"}, CapabilitySet{}, TimingConfig{}, {agent, out, clock, cost}));
}
