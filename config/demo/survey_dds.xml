<?xml version="1.0" encoding="UTF-8"?>
<!-- natlm demo: QoS of the survey topic natlm/team/survey (modules/demo/src/survey.cpp). The
     participant is config/dds/team.xml's natlm_team (unicast 127.0.0.1, no multicast). The reader
     is best effort, as every team reader on a real field; the writer offers reliable, so that a
     reliable reader of another program matches too, and no deadline (the survey is one burst
     before kick-off). A robot sends its survey chunks in one burst, so the histories keep the whole
     burst (a survey is at most 80 messages per robot) instead of only the last sample per robot. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <data_writer profile_name="natlm_survey_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos></topic>
      <qos><reliability><kind>RELIABLE</kind></reliability></qos>
    </data_writer>
    <data_reader profile_name="natlm_survey_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos></topic>
      <qos><reliability><kind>BEST_EFFORT</kind></reliability></qos>
    </data_reader>
  </profiles>
</dds>
