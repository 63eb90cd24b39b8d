# control: PD law and actuator allocation
