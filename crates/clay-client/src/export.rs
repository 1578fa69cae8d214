//! Reading an `Export` stream: its chunks, in order, are the bytes of one
//! file (an `.npz` state file by default, read with
//! [`clay_core::npz::from_bytes`]). A cut stream is not resumable: a client
//! asks for the whole export again.

use tokio_stream::{Stream, StreamExt};

use crate::{ClientError, pb};

/// Collects an export's chunks into its bytes. A chunk that is not where
/// the bytes so far end, or that runs past the total it announces, is
/// refused (DATA_LOSS).
pub async fn read_chunks<S>(mut stream: S) -> Result<Vec<u8>, tonic::Status>
where
    S: Stream<Item = Result<pb::ExportChunk, tonic::Status>> + Unpin,
{
    let mut bytes = Vec::new();
    while let Some(chunk) = stream.next().await {
        let chunk = chunk?;
        if chunk.offset != bytes.len() as u64 {
            return Err(tonic::Status::data_loss(format!(
                "export chunk at offset {}, {} bytes read so far",
                chunk.offset,
                bytes.len()
            )));
        }
        bytes.extend_from_slice(&chunk.data);
        if bytes.len() as u64 > chunk.total {
            return Err(tonic::Status::data_loss(format!("export of {} bytes runs past {}", bytes.len(), chunk.total)));
        }
    }
    Ok(bytes)
}

/// Exported `.npz` bytes as a state file (the core checks them).
pub fn state_file(bytes: &[u8]) -> Result<clay_core::npz::StateFile, ClientError> {
    Ok(clay_core::npz::from_bytes(bytes)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn chunk(offset: u64, data: &[u8], total: u64) -> Result<pb::ExportChunk, tonic::Status> {
        Ok(pb::ExportChunk { offset, data: data.to_vec(), total })
    }

    #[tokio::test]
    async fn chunks_in_order_make_the_file_and_a_gap_is_refused() {
        let ok = tokio_stream::iter(vec![chunk(0, b"ab", 5), chunk(2, b"cde", 5)]);
        assert_eq!(read_chunks(ok).await.unwrap(), b"abcde");
        let gap = tokio_stream::iter(vec![chunk(0, b"ab", 5), chunk(3, b"de", 5)]);
        assert_eq!(read_chunks(gap).await.unwrap_err().code(), tonic::Code::DataLoss);
        let long = tokio_stream::iter(vec![chunk(0, b"abcdef", 5)]);
        assert_eq!(read_chunks(long).await.unwrap_err().code(), tonic::Code::DataLoss);
    }
}
