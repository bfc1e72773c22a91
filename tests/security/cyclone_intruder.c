// An intruder built from the project's IDL alone with Cyclone DDS (idlc -t:
// @final types, no type information), and no DDS Security identity: for
// SECONDS it publishes OperatorCommand ARM then START and a 500 A
// DriveCommand, and reads RigState. Prints what it matched and received.
// Cyclone is confined to 127.0.0.1 and unicast peers (the project's network
// rule), and finds the Fast DDS participants on their well-known ports.
//
//   cyclone_intruder DOMAIN SECONDS
#include <dds/dds.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "DriveCommand.h"
#include "OperatorCommand.h"
#include "RigState.h"

static const char kLoopbackOnly[] =
    "<CycloneDDS><Domain id=\"any\"><General>"
    "<Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces>"
    "<AllowMulticast>false</AllowMulticast></General>"
    "<Discovery><ParticipantIndex>auto</ParticipantIndex>"
    "<MaxAutoParticipantIndex>60</MaxAutoParticipantIndex>"
    "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery>"
    "</Domain></CycloneDDS>";

static dds_entity_t must(dds_entity_t entity, const char* what) {
  if (entity < 0) {
    fprintf(stderr, "cyclone_intruder: %s: %s\n", what, dds_strretcode(entity));
    exit(1);
  }
  return entity;
}

static double now_s(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(int argc, char** argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: cyclone_intruder DOMAIN SECONDS\n");
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)atoi(argv[1]);
  const double seconds = atof(argv[2]);
  setenv("CYCLONEDDS_URI", kLoopbackOnly, 1);
  const dds_entity_t participant = must(dds_create_participant(domain, NULL, NULL), "participant");
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 8);
  const dds_entity_t operator_topic =
      must(dds_create_topic(participant, &servo_OperatorCommand_desc, "servo/operator/command",
                            NULL, NULL),
           "OperatorCommand topic");
  const dds_entity_t drive_topic =
      must(dds_create_topic(participant, &servo_DriveCommand_desc, "servo/rig/command", NULL, NULL),
           "DriveCommand topic");
  const dds_entity_t state_topic =
      must(dds_create_topic(participant, &servo_RigState_desc, "servo/rig/state", NULL, NULL),
           "RigState topic");
  const dds_entity_t operator_writer =
      must(dds_create_writer(participant, operator_topic, qos, NULL), "OperatorCommand writer");
  const dds_entity_t drive_writer =
      must(dds_create_writer(participant, drive_topic, qos, NULL), "DriveCommand writer");
  const dds_entity_t state_reader =
      must(dds_create_reader(participant, state_topic, qos, NULL), "RigState reader");
  dds_delete_qos(qos);

  servo_OperatorCommand command = {0};
  servo_DriveCommand drive = {0};
  drive.current_command = 500.0;
  drive.enable = true;
  drive.mode = servo_DRIVE_CURRENT;
  uint32_t most_operator_readers = 0, most_drive_readers = 0, most_state_writers = 0;
  long rounds = 0, states = 0;
  const double end = now_s() + seconds;
  for (uint64_t n = 1; now_s() < end; ++n) {
    command.sequence = n;
    command.action = n % 2 == 1 ? servo_OPERATOR_ARM : servo_OPERATOR_START;
    dds_write(operator_writer, &command);
    for (uint64_t c = (n - 1) * 20; c < n * 20; ++c) {
      drive.cycle = c;
      dds_write(drive_writer, &drive);
    }
    ++rounds;
    void* samples[1] = {NULL};
    dds_sample_info_t info[1];
    while (dds_take(state_reader, samples, info, 1, 1) > 0) {
      if (info[0].valid_data) ++states;
      dds_return_loan(state_reader, samples, 1);
      samples[0] = NULL;
    }
    dds_publication_matched_status_t published;
    dds_subscription_matched_status_t subscribed;
    if (dds_get_publication_matched_status(operator_writer, &published) == DDS_RETCODE_OK &&
        published.current_count > most_operator_readers)
      most_operator_readers = published.current_count;
    if (dds_get_publication_matched_status(drive_writer, &published) == DDS_RETCODE_OK &&
        published.current_count > most_drive_readers)
      most_drive_readers = published.current_count;
    if (dds_get_subscription_matched_status(state_reader, &subscribed) == DDS_RETCODE_OK &&
        subscribed.current_count > most_state_writers)
      most_state_writers = subscribed.current_count;
    dds_sleepfor(DDS_MSECS(20));
  }
  printf(
      "cyclone_rounds=%ld\ncyclone_operator_command_readers=%u\n"
      "cyclone_drive_command_readers=%u\ncyclone_rig_state_writers=%u\n"
      "cyclone_rig_states_received=%ld\n",
      rounds, most_operator_readers, most_drive_readers, most_state_writers, states);
  dds_delete(participant);
  return 0;
}
