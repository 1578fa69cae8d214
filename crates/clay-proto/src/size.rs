//! Encoded sizes of messages, for the servers that cut frames and exports
//! under a message limit (which is on the encoded message, envelope and
//! all) without depending on prost themselves.

/// Bytes `m` takes encoded.
pub fn encoded_len<M: prost::Message>(m: &M) -> usize {
    m.encoded_len()
}

/// Bytes `m` adds to a message it is a repeated or singular field of,
/// field number below 16: the key byte, the length and the body.
pub fn field_len<M: prost::Message>(m: &M) -> usize {
    let n = m.encoded_len();
    1 + prost::encoding::encoded_len_varint(n as u64) + n
}

/// Bytes `data.len()` bytes add as a `bytes` field (field number below 16).
pub fn bytes_field_len(data: usize) -> usize {
    1 + prost::encoding::encoded_len_varint(data as u64) + data
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::v1 as pb;

    #[test]
    fn a_field_is_its_key_its_length_and_its_body() {
        let tile = pb::Tile { row_start: 300, rows: 4, mass: vec![7; 200], obstacle: vec![1; 50] };
        let frame = pb::Frame { tiles: vec![tile.clone(), tile.clone()], ..Default::default() };
        assert_eq!(encoded_len(&frame), 2 * field_len(&tile));
        let chunk = pb::ExportChunk { data: vec![0; 1000], offset: 0, total: 0 };
        assert_eq!(encoded_len(&chunk), bytes_field_len(1000));
    }
}
